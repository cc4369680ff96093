"""Teachers at evaluation time (the chapter's robot asks its user at an unseen r-state and
keeps the answer): nobody to ask ends the run, the scripted or a hand teacher answers, and
stored answers are r-actions of the policy folder's learned.pl the next time it loads."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from pyrelrl.learn import Policy
from pyrelrl.learn.learned import entries_of
from pyrelrl.robot import cli
from pyrelrl.robot.evaluation import evaluate_policy
from pyrelrl.robot.maps import RobotMap
from pyrelrl.robot.spec import shipped_policy
from pyrelrl.robot.teaching import TEACHERS, HandTeacher, Taught, store_taught
from pyrelrl.robot.teleop import keys_to_command

KEEP = 12  # r-actions left in the copied policy: most r-states of a run are then unseen


@pytest.fixture
def sparse_policy(tmp_path: Path) -> Path:
    """The shipped navigate policy with only its first KEEP r-actions."""
    folder = tmp_path / "navigate"
    shutil.copytree(shipped_policy("navigate"), folder)
    learned = folder / "learned.pl"
    header = learned.read_text().split("\n\n", 1)[0] + "\n\n"
    learned.write_text(header + "\n".join(entries_of(learned)[:KEEP]))
    return folder


def first_navigate_task(m: RobotMap) -> list[int]:
    return [next(i for i, t in enumerate(m.tasks) if t.kind == "navigate")]


def test_without_a_teacher_an_unseen_rstate_ends_the_run(sparse_policy: Path, map1: RobotMap):
    with Policy.load(sparse_policy) as pol:
        res = evaluate_policy(
            pol, map1, "discrete", tasks=first_navigate_task(map1), teacher=None, max_steps=300
        )
    row = res["per_task"][0]
    assert row["reason"] == "no_action" and not row["success"]
    assert res["unanswered"] == 1 and res["teacher_share"] == 0.0


def test_stored_answers_are_r_actions_the_next_load_uses(sparse_policy: Path, map1: RobotMap):
    tasks = first_navigate_task(map1)

    def alone() -> dict:
        with Policy.load(sparse_policy) as pol:
            return evaluate_policy(pol, map1, "discrete", tasks=tasks, teacher=None, max_steps=300)

    before = alone()["per_task"][0]
    taught = Taught()
    with Policy.load(sparse_policy) as pol:
        first = evaluate_policy(pol, map1, "discrete", tasks=tasks, taught=taught, max_steps=300)
        path = store_taught(pol, taught)
    assert path == sparse_policy / "learned.pl"
    assert first["per_task"][0]["stored"] == len(taught.entries) > 0
    assert first["teacher_share"] > 0
    entries = entries_of(path)
    assert len(entries) == KEEP + len(taught.entries)
    assert "from evaluation on map1, task" in entries[-1]
    after = alone()  # what was taught now answers by itself: the run gets further alone
    assert after["teacher_share"] == 0.0
    assert after["per_task"][0]["decisions"] > before["decisions"]


def test_a_hand_teacher_answers_with_the_keys_held(
    sparse_policy: Path, map1: RobotMap, monkeypatch
):
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    monkeypatch.setenv("SDL_AUDIODRIVER", "dummy")
    pytest.importorskip("pygame")
    frames: list[int] = []

    def left_after_a_pause(d) -> None:  # nothing held on the first frame of each question
        frames.append(1)
        d.v, d.omega = keys_to_command(False, False, len(frames) % 2 == 0, False)
        d.quit = len(frames) > 40

    from pyrelrl.robot.teleop import HandDriver

    hand = HandTeacher(HandDriver(map1, realtime=False, show=False, on_frame=left_after_a_pause))
    taught = Taught()
    try:
        with Policy.load(sparse_policy) as pol:
            res = evaluate_policy(
                pol,
                map1,
                "discrete",
                tasks=first_navigate_task(map1),
                teacher=hand,
                taught=taught,
                max_steps=300,
            )
    finally:
        hand.close()
    assert res["per_task"][0]["teacher"] > 0
    assert taught.entries and all("turn_left" in text for _, text in taught.entries)


def test_the_command_line_offers_every_teacher():
    assert cli.TEACHERS == TEACHERS
