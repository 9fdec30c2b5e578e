"""nh_sim: simulators and controllers for nonholonomic systems (Bloch, ch. 1)."""
