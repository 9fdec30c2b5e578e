<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>nh_sim</name>
  <version>0.1.0</version>
  <description>Simulators and controllers for nonholonomic vehicles and mechanical systems
    (Bloch, Nonholonomic Mechanics and Control, ch. 1) over ROS 2 topics.</description>
  <maintainer email="nh_sim@example.org">nh_sim developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <!-- optional at run time (nh_sim.compiled): the simulators step by machine code with it -->
  <exec_depend>python3-numba</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-sympy</test_depend>

  <!-- the docs (doc/, rosdoc2's layout): Sphinx with myst-parser; sympy renders the equations -->
  <doc_depend>python3-sphinx</doc_depend>
  <doc_depend>python3-myst-parser</doc_depend>
  <doc_depend>python3-sphinx-rtd-theme</doc_depend>
  <!-- sphinx-mathjax-offline (the MathJax the site renders with) has no rosdep key:
       pip install '.[docs]' -->
  <doc_depend>python3-sympy</doc_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
