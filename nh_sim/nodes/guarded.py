"""A node whose callbacks survive an unexpected exception.

rclpy's executor re-raises an exception from a timer, subscription or service
callback and the node dies with it. :class:`GuardedNode` wraps every callback it
is given (timers, subscriptions, services, the three parameter callbacks): an unexpected
exception is logged once per callback (with its traceback), counted for the
node's diagnostics (:attr:`GuardedNode.callback_exceptions`), and the node keeps
serving. A service answers with its default response (a ``Trigger`` says why it
failed); a set-parameters callback refuses the change with the reason.

Expected failures (a bad command, a refused parameter) are not exceptions: the
nodes check and refuse them. This is the net under everything else.

Input that does nothing is said once, naming the fix (:meth:`GuardedNode.warn_once`):
logged once and kept in :attr:`GuardedNode.warnings` for the node's diagnostics. A
set of a parameter the node does not have is refused naming it and the nearest name.

A node is destroyed with its rcl node and entities finalised outside the GIL
(:meth:`GuardedNode.destroy_node`), so that a teardown stuck in the middleware can be
bounded from Python (:func:`nh_sim.main.run_node`).
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import traceback
import warnings
import weakref
from collections import Counter

from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.node import Node

from nh_sim.nodes.parameters import unknown_parameter


_LIVE = weakref.WeakSet()  # every GuardedNode built and not yet destroyed


finalising = None  # the rcl function finalise_without_gil is in (main: a stuck teardown)
# the rcl finalisation of each kind of entity rclpy lists on a node (Node.publishers ...)
RCL_FINI = {'publishers': 'rcl_publisher_fini', 'subscriptions': 'rcl_subscription_fini',
            'clients': 'rcl_client_fini', 'services': 'rcl_service_fini'}


def finalise_without_gil(function: str, *pointers: int) -> None:
    """The rcl function ``function`` (``rcl_node_fini``, ``rcl_publisher_fini`` ...) on
    the rcl objects at ``pointers`` (their handles' ``pointer``), called through ctypes,
    which releases the GIL while rcl runs; a code other than RCL_RET_OK is warned.

    Why: a teardown can hang in the middleware, and rclpy makes these calls holding the
    GIL, so that no Python thread could end the process (main.run_node's bound). The one
    understood: the rmw node of the context's last node takes Fast DDS's participant with
    it (rmw_fastrtps ``decrement_context_impl_ref_count`` -> ``destroy_participant`` ->
    ``DomainParticipant::set_listener(nullptr)``), which waits, with no timeout, until no
    participant-listener callback is in flight (``cv_gs_.wait_until(lock,
    steady_clock::time_point::max(), ...)``, Fast DDS 2.14.5). The wheels are built on
    glibc 2.28, which has no ``pthread_cond_clockwait``: libstdc++ moves the steady
    deadline to the system clock, the sum overflows, ``pthread_cond_timedwait`` gets a
    negative ``tv_nsec`` and returns EINVAL at once *without releasing the mutex*
    ``mtx_gs_``, and the wait loops; the discovery callback in flight (another process's
    node leaving) needs that mutex to say it is done (``~Sentry``): neither ever goes on
    (eProsima/Fast-DDS#6513; bench/set_listener_wait.cpp). Another, seen once in
    ``rcl_service_fini`` (10 s, the GIL held), is not understood yet."""
    global finalising
    rcl = ctypes.CDLL('librcl.so')  # the one rclpy loaded (same soname)
    call = getattr(rcl, function)
    call.argtypes, call.restype = [ctypes.c_void_p] * len(pointers), ctypes.c_int
    finalising = function
    code = call(*pointers)
    finalising = None
    if code:
        rcl.rcutils_reset_error()
        warnings.warn(f'{function} returned {code}', RuntimeWarning)


def destroy_nodes(context) -> None:
    """Destroy every GuardedNode of ``context`` not destroyed yet, also one whose
    constructor raised after its rclpy Node was made (else the garbage collector destroys
    it, perhaps after rclpy has shut down: a hang or an error at exit)."""
    for node in list(_LIVE):
        if node.context is context:
            node.destroy_node()


class GuardedNode(Node):
    """A :class:`rclpy.node.Node` that logs, counts and survives callback exceptions."""

    # A node whose callbacks take the message info (rclpy passes it to a callback of two
    # arguments) is spun by SingleThreadedExecutor: EventsExecutor, which spins the
    # others (nh_sim.main), passes the message alone (rclpy 7.1).
    takes_message_info = False

    def __init__(self, *args, **kwargs) -> None:
        self.callback_exceptions: Counter[str] = Counter()
        self.warnings: dict[str, str] = {}  # key: what to do about it (warn_once)
        self.warning_subscriptions = []  # not the node's interface: they only warn
        super().__init__(*args, **kwargs)
        _LIVE.add(self)

    def destroy_node(self) -> None:
        """rclpy's, with every rcl object that reaches the middleware finalised by
        :func:`finalise_without_gil`: the node's and its entities' handles are held in use
        while rclpy destroys them, so rclpy only marks them; each entity is finalised, its
        handle let go (rclpy's own fini then finds it done: a no-op), then the node's
        rosout publisher and the node itself, the same way. On the way out rclpy's deleter
        of the node tries the rosout publisher again, finds the node gone and says so
        (silenced here: it is done)."""
        if self not in _LIVE:
            return super().destroy_node()
        _LIVE.discard(self)
        entities = [(entity.handle, fini) for kind, fini in RCL_FINI.items()
                    for entity in getattr(self, kind)]
        with warnings.catch_warnings():
            warnings.filterwarnings('ignore', 'Failed to fini rosout publisher', RuntimeWarning)
            with self.handle, contextlib.ExitStack() as held:
                for handle, _ in entities:
                    held.enter_context(handle)
                super().destroy_node()
                node = self.handle.pointer
                for handle, fini in entities:
                    finalise_without_gil(fini, handle.pointer, node)
                held.close()
                finalise_without_gil('rcl_logging_rosout_fini_publisher_for_node', node)
                finalise_without_gil('rcl_node_fini', node)

    def create_steady_timer(self, period: float, callback):
        """A timer on the steady clock: it fires whatever the node's clock says (with
        ``use_sim_time`` and no ``/clock`` yet, a timer on the node's clock never fires)."""
        return self.create_timer(period, callback,
                                 clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _guard(self, what: str, callback, on_error=lambda error, *args: None):
        @functools.wraps(callback)
        def guarded(*args):
            try:
                return callback(*args)
            except Exception as error:  # noqa: BLE001 -- the node must keep serving
                if not self.context.ok():
                    return on_error(error, *args)  # shut down under it (Ctrl-C): no fault
                self.callback_exceptions[what] += 1
                if self.callback_exceptions[what] == 1:
                    self.get_logger().error(
                        f'{what}: unexpected {type(error).__name__}: {error} (the node goes '
                        f'on; logged once, counted in diagnostics)\n'
                        + ''.join(traceback.format_exception(error)))
                return on_error(error, *args)
        return guarded

    @property
    def callback_exception_count(self) -> int:
        return sum(self.callback_exceptions.values())

    def warn_once(self, key: str, text: str) -> None:
        """Log ``text`` the first time ``key`` comes; keep it for the diagnostics."""
        if key not in self.warnings:
            self.warnings[key] = text
            self.get_logger().warning(f'{text} (said once; also in /diagnostics)')

    @property
    def warning_text(self) -> str:
        """The diagnostics' ``warnings`` value: every warning said, in order, or ''."""
        return '; '.join(self.warnings.values())

    def create_warning_subscription(self, msg_type, topic: str, text: str, qos):
        """A subscription on ``topic`` whose messages do nothing but warn ``text`` once
        (a command on a topic the node does not use now); not part of the interface."""
        subscription = self.create_subscription(
            msg_type, topic, lambda _: self.warn_once(topic, text), qos)
        self.warning_subscriptions.append(subscription)
        return subscription

    def set_parameters_atomically(self, parameter_list):
        """rclpy's, with a set of a parameter the node does not have refused by name
        (rclpy's own refusal lists no name: 'undeclared parameter(s): []')."""
        unknown = [p.name for p in parameter_list if not self.has_parameter(p.name)]
        if unknown:
            known = self.list_parameters([], 0).names
            return SetParametersResult(successful=False, reason='; '.join(
                unknown_parameter(name, known) for name in unknown))
        return super().set_parameters_atomically(parameter_list)

    def create_timer(self, timer_period_sec, callback, *args, **kwargs):
        name = getattr(callback, '__name__', 'timer')
        return super().create_timer(timer_period_sec, self._guard(f'timer {name}', callback),
                                    *args, **kwargs)

    def create_subscription(self, msg_type, topic, callback, *args, **kwargs):
        return super().create_subscription(
            msg_type, topic, self._guard(f'subscription {topic}', callback), *args, **kwargs)

    def create_service(self, srv_type, srv_name, callback, *args, **kwargs):
        def answer_anyway(error, request, response):
            if hasattr(response, 'success'):
                response.success = False
                response.message = f'unexpected {type(error).__name__}: {error}'
            return response
        return super().create_service(
            srv_type, srv_name, self._guard(f'service {srv_name}', callback, answer_anyway),
            *args, **kwargs)

    def add_pre_set_parameters_callback(self, callback):
        return super().add_pre_set_parameters_callback(
            self._guard('pre-set-parameters callback', callback,
                        lambda error, parameters: parameters))

    def add_on_set_parameters_callback(self, callback):
        def refuse(error, parameters):
            return SetParametersResult(successful=False,
                                       reason=f'unexpected {type(error).__name__}: {error}')
        return super().add_on_set_parameters_callback(
            self._guard('set-parameters callback', callback, refuse))

    def add_post_set_parameters_callback(self, callback):
        return super().add_post_set_parameters_callback(
            self._guard('post-set-parameters callback', callback))
