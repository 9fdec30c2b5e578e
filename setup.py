from glob import glob

from setuptools import find_packages, setup

package_name = 'nh_sim'
executables = ['disk_sim', 'sleigh_sim', 'roller_racer_sim', 'unicycle_rotor_sim',
               'cart_pendulum_sim', 'satellite_sim', 'fleet_sim', 'planner', 'stabiliser',
               'recorder', 'falling_disk_sim', 'knife_edge_sim', 'declared_sim',
               'toda_sim', 'rigid_body_sim', 'rattleback_sim', 'gait_planner',
               'heisenberg_sim', 'ball_sim', 'bicycle_sim', 'car_sim', 'trailer_sim']
record = ['mcap', 'mcap-ros2-support']  # MCAP files with the ROS 2 profile (recorder)
declared = ['sympy']  # declared_sim derives a system file's equations at run time
# the Sphinx site in doc/ (./dev docs; built by the test suite too, so part of `test`): the
# theme rosdoc2 uses, MathJax bundled (the site renders its math without a network)
docs = ['sphinx', 'myst-parser', 'sphinx-rtd-theme', 'sphinx-mathjax-offline', *declared]
peers = ['bicycleparameters']  # the Whipple bicycle's own linear model, a test oracle
# the equations and integrators compiled to machine code (nh_sim.compiled; optional)
fast = ['numba']

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test', 'bench']),
    # the packages' root said outright: an editable install (./dev) is then a .pth file to
    # the checkout, without setuptools' 'Editable installation' notice about folders
    # named like the package (its meta-path finder, chosen when the root is implicit)
    package_dir={'': '.'},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
        ('share/' + package_name + '/systems', glob('systems/*.yaml')),
    ],
    python_requires='>=3.10',
    install_requires=['setuptools', 'numpy', 'scipy'],
    extras_require={
        'ros': ['ros-jazzy-rclpy[fastrtps]', 'ros-jazzy-common-interfaces'],
        'record': record,
        'declared': declared,
        'docs': docs,
        'fast': fast,
        # pytest-xdist: four workers (pytest.ini); pytest-randomly: random order, seed printed
        'test': ['hypothesis', 'pytest', 'pytest-xdist', 'pytest-randomly', *declared,
                 'colcon-common-extensions', *record, *docs, *peers, *fast],
        'plot': ['matplotlib'],
        'bench': ['ompl'],  # bench/car_planning.py: Reeds-Shepp and control planners
    },
    zip_safe=True,
    maintainer='nh_sim developers',
    maintainer_email='nh_sim@example.org',
    description='Simulators and controllers for nonholonomic systems (Bloch, ch. 1) on ROS 2',
    license='Apache-2.0',
    entry_points={
        # nh_sim.console: a Ctrl-C during the imports is a request to stop, not lost
        'console_scripts': [f'{name} = nh_sim.console:{name}' for name in executables],
    },
)
