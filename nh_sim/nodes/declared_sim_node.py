"""``declared_sim``: the generic simulator node for a system declared in a YAML file.

The read-only string parameter ``system_file`` names the file (as given, relative
to the directory the node started in, else among the installed examples
share/nh_sim/systems; a file in none names every place searched);
the node builds the model class of :mod:`nh_sim.models.system_file` from it and is
then :class:`~nh_sim.nodes.sim_node.SimNode` with every parameter, topic and
service of a built-in simulator. A malformed file ends the start with exit code 2
and one line "file:line: reason".
"""

from __future__ import annotations

from nh_sim.mechanics.yaml_system import resolve
from nh_sim.models.base import Model
from nh_sim.models.system_file import model_class
from nh_sim.nodes.guarded import GuardedNode
from nh_sim.nodes.parameters import ParameterError, Spec, declare
from nh_sim.nodes.sim_node import SimNode, common_specs

SYSTEM_FILE = Spec('system_file', '', 'the YAML file declaring the system (relative paths: '
                   'the directory the node started in, then share/nh_sim/systems)', read_only=True)


class DeclaredSimNode(SimNode):
    """SimNode of the model class built from ``system_file``."""

    def __init__(self, node_name: str, **node_kwargs) -> None:
        GuardedNode.__init__(self, node_name, **node_kwargs)
        path = declare(self, [SYSTEM_FILE])['system_file']
        if not path:
            raise ParameterError('system_file', 'give the YAML file of the system, e.g. '
                                 '-p system_file:=vertical_disk.yaml')
        own = [spec.name for spec in common_specs(Model)] + [SYSTEM_FILE.name, 'use_sim_time']
        self._setup(model_class(resolve(path), reserved_parameters=own, log=self.get_logger()))
