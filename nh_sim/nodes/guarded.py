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
"""

from __future__ import annotations

import functools
import traceback
import weakref
from collections import Counter

from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.node import Node

from nh_sim.nodes.parameters import unknown_parameter


_LIVE = weakref.WeakSet()  # every GuardedNode built and not yet destroyed


def destroy_nodes(context) -> None:
    """Destroy every GuardedNode of ``context`` not destroyed yet, also one whose
    constructor raised after its rclpy Node was made (else the garbage collector destroys
    it, perhaps after rclpy has shut down: a hang or an error at exit)."""
    for node in list(_LIVE):
        if node.context is context:
            node.destroy_node()


class GuardedNode(Node):
    """A :class:`rclpy.node.Node` that logs, counts and survives callback exceptions."""

    def __init__(self, *args, **kwargs) -> None:
        self.callback_exceptions: Counter[str] = Counter()
        self.warnings: dict[str, str] = {}  # key: what to do about it (warn_once)
        self.warning_subscriptions = []  # not the node's interface: they only warn
        super().__init__(*args, **kwargs)
        _LIVE.add(self)

    def destroy_node(self) -> None:
        _LIVE.discard(self)
        super().destroy_node()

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
