"""The every-position check of the one greedy rule (slow tier): on all 175,168 won 8x8
positions, Python's ``Policy.act`` and ``relrl:best_action/5`` (and ``best_fresh_action/6``
with a visited list) choose the same r-action for the shipped policy. One backend: the fast
tier compares both on samples (``test_krk_parity.py``)."""

from __future__ import annotations

import pytest

from pyrelrl.engine import get_prolog
from tests.krk.krk_parity import compare, loaded


@pytest.mark.slow
def test_python_and_prolog_choose_alike_on_every_won_8x8_position(tb8):
    board = tb8.board
    everything = [board.position_at(int(i), "w") for i in tb8.won_white_indices()]
    assert len(everything) == 175_168
    for policy in loaded(get_prolog("janus")):
        res = compare(policy, 8, everything, seed=0)
        print(res)
        assert res["plain_disagree"] == res["fresh_disagree"] == 0, res
