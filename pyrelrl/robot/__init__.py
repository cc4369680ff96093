"""Robot domain, Python side: pymunk world, maps, sensors, landmarks, experts and traces.

Typical use::

    from pyrelrl.robot import load_map, World, make_driver, run_task
    m = load_map("map1")
    task = m.tasks[0]
    result = run_task(World(m), task, make_driver("planner", m, task), seed=0)
"""

from pyrelrl.robot.experts import DRIVERS, PlannerExpert, discrete_action, make_driver
from pyrelrl.robot.landmarks import Landmark, Landmarks, extract
from pyrelrl.robot.maps import RobotMap, Task, load_map
from pyrelrl.robot.observation import Observation
from pyrelrl.robot.places import PlaceClassifier, default_classifier
from pyrelrl.robot.run import RunResult, run_task
from pyrelrl.robot.traces import Trace, read_trace, record_task, write_trace
from pyrelrl.robot.world import ACTIONS, CONTROL_HZ, DISCRETE_COMMANDS, World

__all__ = [
    "ACTIONS",
    "CONTROL_HZ",
    "DISCRETE_COMMANDS",
    "DRIVERS",
    "Landmark",
    "Landmarks",
    "Observation",
    "PlaceClassifier",
    "PlannerExpert",
    "RobotMap",
    "RunResult",
    "Task",
    "Trace",
    "World",
    "default_classifier",
    "discrete_action",
    "extract",
    "load_map",
    "make_driver",
    "read_trace",
    "record_task",
    "run_task",
    "write_trace",
]
