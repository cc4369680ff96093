"""pyrelrl: relational reinforcement learning whose knowledge lives in SWI-Prolog."""

__version__ = "0.1.0"
