"""Learning end to end on the toy grid: cloning, rQ-learning / SARSA / Q(lambda), exploration,
seeding, checkpoints, LWR."""

from __future__ import annotations

import json

import numpy as np
import pytest

from examples.gridworld.gridworld import ExpertTeacher, GridEnv, expert_move
from pyrelrl.engine import Term
from pyrelrl.errors import CheckpointError
from pyrelrl.learn import (
    Domain,
    Frame,
    LWRDatabase,
    QTable,
    RQLearning,
    Sarsa,
    Transition,
    WatkinsQLambda,
    clone,
    explore,
    offered,
    run_episode,
    seed_q,
    train,
)
from pyrelrl.learn.checkpoint import LATEST, PREVIOUS, load_checkpoint, save_checkpoint
from tests.conftest import TOY_RULES


def expert_frames(
    env: GridEnv,
    episodes: int,
    seed: int,
    noise: float,
    kind: str = "nav",
    source: str = "expert.jsonl",
):
    """Frames from a scripted expert, as a trace reader would produce them."""
    rng = np.random.default_rng(seed)
    index = 0
    for e in range(episodes):
        state, _ = env.reset(seed=seed * 1000 + e)
        for _ in range(env.max_steps):
            action = expert_move(env.pos, env.goal, rng, noise)
            yield Frame(state, {kind: action}, source, index)
            index += 1
            state, _, done, trunc, _ = env.step({kind: action})
            if done or trunc:
                break


def greedy_success(env: GridEnv, domain: Domain, agents, episodes: int = 60) -> tuple[float, float]:
    """Success rate and mean steps / optimal steps of the greedy policy."""
    for a in agents.values():
        a.learning = False
    ok, ratios = 0, []
    for e in range(episodes):
        env.reset(seed=10_000 + e)
        optimal = env.distance()
        res = run_episode(env, domain, agents, np.random.default_rng(e), seed=10_000 + e)
        if res.info.get("success"):
            ok += 1
            ratios.append(res.steps / optimal)
    for a in agents.values():
        a.learning = True
    return ok / episodes, float(np.mean(ratios)) if ratios else float("inf")


def test_cloning_counts_per_kind_and_is_incremental(toy):
    env = GridEnv()
    first = clone(toy, expert_frames(env, 5, seed=1, noise=0.0))
    assert first.frames > 0 and first.induced["nav"] == len(toy.r_action_ids("nav"))
    again = clone(toy, expert_frames(env, 5, seed=1, noise=0.0))
    assert again.induced["nav"] == 0  # the same traces add nothing
    more = clone(toy, expert_frames(env, 20, seed=2, noise=0.4, source="noisy.jsonl"))
    assert len(toy.r_action_ids("nav")) == first.induced["nav"] + more.induced["nav"]
    learned = toy.learned.path.read_text()
    assert "from noisy.jsonl frame" in learned and "from expert.jsonl frame" in learned


@pytest.mark.parametrize("algorithm", ["q", "sarsa", "qlambda"])
def test_learning_over_cloned_r_actions_finds_the_optimal_policy(toy, algorithm):
    env = GridEnv()
    clone(toy, expert_frames(env, 40, seed=3, noise=0.5))  # good and bad r-actions
    cls = {"q": RQLearning, "sarsa": Sarsa, "qlambda": WatkinsQLambda}[algorithm]
    agents = {"nav": cls(q=QTable(-1.0))}
    before, _ = greedy_success(env, toy, agents)
    train(env, toy, agents, episodes=800, seed=7, progress=False)
    rate, ratio = greedy_success(env, toy, agents)
    assert rate == 1.0
    if algorithm == "qlambda":
        # lambda-returns average over the ground instances of an r-state (the r-MDP is not
        # Markov at the edges of the board), which can leave one r-state slightly off.
        assert ratio < 1.05
    else:
        assert ratio == pytest.approx(1.0)  # every greedy path is a shortest path
    assert before < 1.0


def test_postcondition_r_actions_learn_too(toy):
    env = GridEnv(kinds=("navp",))
    clone(toy, expert_frames(env, 40, seed=4, noise=0.5, kind="navp"))
    agents = {"navp": RQLearning()}
    train(env, toy, agents, episodes=300, seed=8, progress=False)
    rate, ratio = greedy_success(env, toy, agents)
    assert rate == 1.0 and ratio == pytest.approx(1.0)


def test_exploration_asks_the_teacher_until_nothing_new(toy):
    env = GridEnv()
    teacher = ExpertTeacher(env)
    report = explore(env, toy, teacher, seed=5, patience=10, max_episodes=300)
    assert report.converged
    assert report.per_episode[-10:] == [0] * 10
    assert report.induced["nav"] == len(toy.r_action_ids("nav")) == teacher.asked
    # Every r-state of the 6x6 grid (except at the goal) now has an r-action.
    for x in range(6):
        for y in range(6):
            if (x, y) != (3, 3):
                assert toy.applicable("nav", env_state(x, y, 3, 3))


def env_state(x, y, gx, gy):
    from pyrelrl.engine import Term

    return Term("grid", x, y, gx, gy, 6)


def test_no_applicable_r_action_ends_the_episode_with_the_penalty(toy):
    env = GridEnv()
    res = run_episode(
        env, toy, {"nav": RQLearning()}, np.random.default_rng(0), seed=1, no_action_reward=-10.0
    )
    assert res.terminated and res.no_action["nav"] == 1 and res.reward["nav"] == -10.0


def test_all_r_actions_then_seeding_from_traces(toy):
    env = GridEnv()
    assert toy.all_r_actions("nav") == 36
    episodes = []
    rng = np.random.default_rng(0)
    for e in range(30):
        state, _ = env.reset(seed=e)
        steps = []
        for _ in range(env.max_steps):
            a = expert_move(env.pos, env.goal, rng)
            s2, r, done, trunc, _ = env.step({"nav": a})
            steps.append(Transition(state, {"nav": a}, r, s2, done))
            state = s2
            if done or trunc:
                break
        episodes.append(steps)
    q = QTable(-1.0)
    skipped = seed_q(toy, {"nav": q}, episodes, sweeps=3)
    assert skipped == {"nav": 0}
    agents = {"nav": RQLearning(q=q)}
    rate, ratio = greedy_success(env, toy, agents)
    assert rate == 1.0 and ratio == pytest.approx(1.0)  # seeded Q alone already acts well


def test_resume_from_checkpoint_equals_uninterrupted_run(prolog, tmp_path):
    def run(folder, stop_at=None, resume=False):
        with Domain(TOY_RULES, prolog=prolog, learned=folder / "learned.pl") as d:
            env = GridEnv()
            teacher = ExpertTeacher(env)  # r-actions are induced during training as well
            agents = {"nav": WatkinsQLambda()}
            out = train(
                env,
                d,
                agents,
                episodes=stop_at or 60,
                seed=11,
                run=folder,
                checkpoint_every=20,
                resume=resume,
                progress=False,
                teacher=teacher,
            )
            return agents["nav"].q.to_json(), d.learned.path.read_text(), out

    whole_q, whole_learned, whole = run(tmp_path / "a")
    run(tmp_path / "b", stop_at=40)
    # Simulate a crash after episode 40's checkpoint: clauses learned later are lost.
    q, learned, resumed = run(tmp_path / "b", resume=True)
    assert resumed.resumed_from == 40
    assert q == whole_q
    assert learned == whole_learned
    assert resumed.history == whole.history


def test_resume_refuses_another_runs_checkpoint(prolog, tmp_path):
    def run(seed, kind="nav", resume=False):
        with Domain(TOY_RULES, prolog=prolog, learned=tmp_path / "learned.pl") as d:
            train(
                GridEnv(),
                d,
                {kind: RQLearning()},
                episodes=4,
                seed=seed,
                run=tmp_path,
                checkpoint_every=2,
                resume=resume,
                progress=False,
            )

    run(seed=1)
    before = sorted(p.read_bytes() for p in tmp_path.iterdir() if p.is_file())
    with pytest.raises(CheckpointError, match="seed 1, not 2; resume with the same seed"):
        run(seed=2, resume=True)
    with pytest.raises(CheckpointError, match=r"kinds \['nav'\], this run learns \['other'\]"):
        run(seed=1, kind="other", resume=True)
    assert sorted(p.read_bytes() for p in tmp_path.iterdir() if p.is_file()) == before


def test_corrupt_checkpoint_falls_back_to_the_previous_one(tmp_path, capsys):
    save_checkpoint(tmp_path, {"episode": 1})
    save_checkpoint(tmp_path, {"episode": 2})
    assert load_checkpoint(tmp_path) == {"episode": 2}
    latest = tmp_path / LATEST
    latest.write_text(latest.read_text()[:-10])  # truncated
    assert load_checkpoint(tmp_path) == {"episode": 1}
    assert "truncated" in capsys.readouterr().err
    body = json.loads((tmp_path / PREVIOUS).read_text())
    body["payload"]["episode"] = 99  # tampered: checksum no longer matches
    (tmp_path / PREVIOUS).write_text(json.dumps(body))
    with pytest.raises(CheckpointError, match="checksum"):
        load_checkpoint(tmp_path)


def test_lwr_regresses_within_an_r_state():
    rs_a, rs_b = ("a",), ("b",)
    db = LWRDatabase(scale=[1.0, 1.0])
    rng = np.random.default_rng(0)
    for _ in range(200):
        x = rng.uniform(-2, 2, size=2)
        db.add(rs_a, x, [0.5 * x[0] - 0.2 * x[1], 1.0])
    db.add(rs_b, [0.0, 0.0], [9.0, 9.0])
    pred = db.predict(rs_a, [1.0, 0.5])
    assert pred == pytest.approx([0.4, 1.0], abs=1e-2)
    assert db.predict(rs_b, [0.1, 0.0]) == pytest.approx([9.0, 9.0])
    assert db.predict(("unseen",), [0.0, 0.0]) is None
    assert db.predict(rs_b, [50.0, 50.0]) is None  # too far for any weight
    assert LWRDatabase.from_json(db.to_json(), [1.0, 1.0]).predict(
        rs_a, [1.0, 0.5]
    ) == pytest.approx(pred)


def test_offered_drops_only_what_leads_back():
    back = {"b1", "b2"}
    app = {1: ["a", "b1"], 2: ["b2"], 3: ["c"]}
    assert offered(app, revisits=back.__contains__) == {1: ["a"], 3: ["c"]}
    # Nothing fresh at all: keep everything rather than leave the agent without a choice.
    assert offered({2: ["b1", "b2"]}, revisits=back.__contains__) == {2: ["b1", "b2"]}


def test_offered_keeps_last_resorts_for_when_nothing_else_is_left():
    back = {"b1", "b2"}
    app = {1: ["b1"], 2: ["b2", "c"], 9: ["b1", "d"]}
    assert offered(app, {9}) == {1: ["b1"], 2: ["b2", "c"]}
    assert offered(app, {9}, back.__contains__) == {2: ["c"]}
    assert offered({1: ["b1"], 9: ["b2", "d"]}, {9}, back.__contains__) == {9: ["d"]}
    # Everything leads back: the regular r-actions, unfiltered.
    assert offered({1: ["b1"], 9: ["b2"]}, {9}, back.__contains__) == {1: ["b1"]}
    assert offered({9: ["b1"]}, {9}) == {9: ["b1"]}
    assert offered(app) == app


def test_a_domain_without_last_resort_facts_has_none(toy):
    assert toy.last_resorts() == frozenset()


def test_avoid_revisits_needs_an_env_that_can_tell(toy):
    env = GridEnv()
    with pytest.raises(TypeError, match="revisits"):
        run_episode(env, toy, {"nav": RQLearning()}, np.random.default_rng(0), avoid_revisits=True)


def test_a_learned_file_attached_and_saved_again_is_unchanged(prolog, tmp_path):
    path = tmp_path / "learned.pl"
    with Domain(TOY_RULES, prolog=prolog, learned=path) as d:
        frames = [((0, 0, 5, 5), "north"), ((5, 5, 0, 0), "south"), ((0, 5, 5, 0), "east")]
        for i, (cells, move) in enumerate(frames):
            d.induce("nav", Term("grid", *cells, 6), Term("move", move), f"frame {i}")
    before = path.read_text()
    assert before.count("% r-action") == 3
    with Domain(TOY_RULES, prolog=prolog, learned=path) as d:
        d.learned.save()
    assert path.read_text() == before
