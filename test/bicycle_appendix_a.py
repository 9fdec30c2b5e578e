"""An oracle independent of the declared mechanics: the closed forms of M, C1, K0, K2 of
Meijaard, Papadopoulos, Ruina & Schwab (2007), Proc. R. Soc. A 463, Appendix A,
in terms of the parameters of their Table 1, written out by hand.

The names are the paper's: T the total (rear frame B, front frame H, both wheels R, F),
A the front assembly (H and F), λ the steer axis tilt, μ = (c/w) cos λ.
"""

from __future__ import annotations

import math

# Table 1 of the paper: the benchmark bicycle
BENCHMARK = dict(w=1.02, c=0.08, lam=math.pi / 10, g=9.81,
                 rR=0.3, mR=2.0, IRxx=0.0603, IRyy=0.12,
                 xB=0.3, zB=-0.9, mB=85.0, IBxx=9.2, IByy=11.0, IBzz=2.8, IBxz=2.4,
                 xH=0.9, zH=-0.7, mH=4.0, IHxx=0.05892, IHyy=0.06, IHzz=0.00708,
                 IHxz=-0.00756, rF=0.35, mF=3.0, IFxx=0.1405, IFyy=0.28)

# the matrices as the paper prints them (its §5 / Table 2), and the speeds of Table 2
PRINTED = dict(
    M=[[80.81722, 2.31941332208709], [2.31941332208709, 0.29784188199686]],
    C1=[[0.0, 33.86641391492494], [-0.85035641456978, 1.68540397397560]],
    K0=[[-80.95, -2.59951685249872], [-2.59951685249872, -0.80329488458618]],
    K2=[[0.0, 76.59734589573222], [0.0, 2.65431523794604]])
WEAVE_SPEED, CAPSIZE_SPEED = 4.292382536341, 6.024262015388  # m/s


def matrices(p):
    """(M, C1, K0, K2) as nested lists, of the Table 1 parameters ``p`` (by symbol)."""
    w, c, lam = p['w'], p['c'], p['lam']
    rR, mR, IRxx, IRyy = p['rR'], p['mR'], p['IRxx'], p['IRyy']
    xB, zB, mB, IBxx, IBzz, IBxz = p['xB'], p['zB'], p['mB'], p['IBxx'], p['IBzz'], p['IBxz']
    xH, zH, mH, IHxx, IHzz, IHxz = p['xH'], p['zH'], p['mH'], p['IHxx'], p['IHzz'], p['IHxz']
    rF, mF, IFxx, IFyy = p['rF'], p['mF'], p['IFxx'], p['IFyy']
    s, co = math.sin(lam), math.cos(lam)
    # the whole bicycle, about the rear contact
    mT = mR + mB + mH + mF
    xT = (xB * mB + xH * mH + w * mF) / mT
    zT = (-rR * mR + zB * mB + zH * mH - rF * mF) / mT
    ITxx = IRxx + IBxx + IHxx + IFxx + mR * rR**2 + mB * zB**2 + mH * zH**2 + mF * rF**2
    ITxz = IBxz + IHxz - mB * xB * zB - mH * xH * zH + mF * w * rF
    IRzz, IFzz = IRxx, IFxx  # the wheels are symmetric about their axles
    ITzz = IRzz + IBzz + IHzz + IFzz + mB * xB**2 + mH * xH**2 + mF * w**2
    # the front assembly, about its own mass centre
    mA = mH + mF
    xA = (xH * mH + w * mF) / mA
    zA = (zH * mH - rF * mF) / mA
    IAxx = IHxx + IFxx + mH * (zH - zA)**2 + mF * (rF + zA)**2
    IAxz = IHxz - mH * (xH - xA) * (zH - zA) + mF * (w - xA) * (rF + zA)
    IAzz = IHzz + IFzz + mH * (xH - xA)**2 + mF * (w - xA)**2
    # about the steer axis; uA the mass centre's distance ahead of it
    uA = (xA - w - c) * co - zA * s
    IAll = mA * uA**2 + IAxx * s**2 + 2 * IAxz * s * co + IAzz * co**2
    IAlx = -mA * uA * zA + IAxx * s + IAxz * co
    IAlz = mA * uA * xA + IAxz * s + IAzz * co
    mu = c / w * co
    SR, SF = IRyy / rR, IFyy / rF
    ST = SR + SF
    SA = mA * uA + mu * mT * xT
    # the matrices
    M = [[ITxx, IAlx + mu * ITxz], [IAlx + mu * ITxz, IAll + 2 * mu * IAlz + mu**2 * ITzz]]
    K0 = [[mT * zT, -SA], [-SA, -SA * s]]
    K2 = [[0.0, (ST - mT * zT) / w * co], [0.0, (SA + SF * s) / w * co]]
    C1 = [[0.0, mu * ST + SF * co + ITxz / w * co - mu * mT * zT],
          [-(mu * ST + SF * co), IAlz / w * co + mu * (SA + ITzz / w * co)]]
    return M, C1, K0, K2
