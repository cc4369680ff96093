"""Learning over r-states and r-actions: the one pipeline (clone -> explore -> seed -> train ->
evaluate -> export), the one greedy Policy, and the pieces it is made of: Q-tables,
rQ-learning, SARSA, Q(lambda), behavioural cloning, exploration with a teacher, Q seeding,
continuous actions (LWR regression, or the chapter's triangulated corrections), checkpoints
and run folders."""

from pyrelrl.learn.agents import ALGORITHMS, RQLearning, Sarsa, WatkinsQLambda, make_agent
from pyrelrl.learn.cloning import CloningReport, Frame, clone
from pyrelrl.learn.config import RunConfig, Schema, load_config
from pyrelrl.learn.domain import Domain, Induced, RState, Violation
from pyrelrl.learn.evaluation import Evaluation, evaluate
from pyrelrl.learn.exploration import ExplorationReport, UniformChooser, explore
from pyrelrl.learn.export import export_policy
from pyrelrl.learn.loop import (
    EpisodeResult,
    RelationalEnv,
    RevisitingEnv,
    Teacher,
    offered,
    run_episode,
)
from pyrelrl.learn.lwr import LWRDatabase
from pyrelrl.learn.pipeline import RunContext, RunSummary, run
from pyrelrl.learn.policy import Decision, GreedyAgent, Policy, greedy, load_tables
from pyrelrl.learn.qtable import QTable
from pyrelrl.learn.runs import RunFolder
from pyrelrl.learn.seeding import Demonstrations, Transition, seed_q
from pyrelrl.learn.train import TrainResult, episode_rng, episode_seed, train
from pyrelrl.learn.triangulation import TriangulatedRegisters

__all__ = [
    "ALGORITHMS",
    "CloningReport",
    "Decision",
    "Demonstrations",
    "Domain",
    "EpisodeResult",
    "Evaluation",
    "ExplorationReport",
    "Frame",
    "GreedyAgent",
    "Induced",
    "LWRDatabase",
    "Policy",
    "QTable",
    "RQLearning",
    "RState",
    "RelationalEnv",
    "RevisitingEnv",
    "RunConfig",
    "RunContext",
    "RunFolder",
    "RunSummary",
    "Sarsa",
    "Schema",
    "Teacher",
    "TrainResult",
    "Transition",
    "TriangulatedRegisters",
    "UniformChooser",
    "Violation",
    "WatkinsQLambda",
    "clone",
    "episode_rng",
    "episode_seed",
    "evaluate",
    "explore",
    "export_policy",
    "greedy",
    "load_config",
    "load_tables",
    "make_agent",
    "offered",
    "run",
    "run_episode",
    "seed_q",
    "train",
]
