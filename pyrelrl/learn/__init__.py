"""Learning over r-states and r-actions: Q-tables, rQ-learning, SARSA, Q(lambda), behavioural
cloning, exploration with a teacher, Q seeding, LWR continuous actions, checkpoints."""

from pyrelrl.learn.agents import ALGORITHMS, RQLearning, Sarsa, WatkinsQLambda, make_agent
from pyrelrl.learn.cloning import CloningReport, Frame, clone
from pyrelrl.learn.domain import Domain, Induced, RState, Violation
from pyrelrl.learn.exploration import ExplorationReport, UniformChooser, explore
from pyrelrl.learn.export import export_policy, load_tables
from pyrelrl.learn.loop import (
    EpisodeResult,
    RelationalEnv,
    RevisitingEnv,
    Teacher,
    offered,
    run_episode,
)
from pyrelrl.learn.lwr import LWRDatabase
from pyrelrl.learn.qtable import QTable
from pyrelrl.learn.seeding import Transition, seed_q
from pyrelrl.learn.train import TrainResult, episode_rng, episode_seed, train

__all__ = [
    "ALGORITHMS",
    "CloningReport",
    "Domain",
    "EpisodeResult",
    "ExplorationReport",
    "Frame",
    "Induced",
    "LWRDatabase",
    "QTable",
    "RQLearning",
    "RState",
    "RelationalEnv",
    "RevisitingEnv",
    "Sarsa",
    "Teacher",
    "TrainResult",
    "Transition",
    "UniformChooser",
    "Violation",
    "WatkinsQLambda",
    "clone",
    "episode_rng",
    "episode_seed",
    "explore",
    "export_policy",
    "load_tables",
    "make_agent",
    "offered",
    "run_episode",
    "seed_q",
    "train",
]
