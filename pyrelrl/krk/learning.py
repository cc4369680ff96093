"""KRK learning pipeline: traces -> behavioural cloning -> Q seeding -> rQ / Q(lambda) ->
evaluation, transfer to other board sizes, and the flat tabular baseline."""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import Term, Var, get_prolog, qualified, t
from pyrelrl.errors import InputError
from pyrelrl.fileio import atomic_write_text
from pyrelrl.krk.board import Board, Move, Position, transform_position
from pyrelrl.krk.experts import HeuristicExpert, NoisyExpert, OptimalExpert
from pyrelrl.krk.game import MATE, ROOK_CAPTURED, STALEMATE, TIMEOUT
from pyrelrl.krk.relational import (
    KIND,
    KRKDomain,
    KRKEnv,
    Rewards,
    move_term,
    position_term,
    term_move,
)
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.krk.traces import TracePly, generate_traces, read_traces
from pyrelrl.learn import QTable, RQLearning, WatkinsQLambda, episode_rng, episode_seed
from pyrelrl.learn.checkpoint import check_resumable, load_checkpoint, save_checkpoint
from pyrelrl.learn.export import LEARNED_FILE, export_policy
from pyrelrl.learn.loop import offered, run_episode
from pyrelrl.paths import domain_dir
from pyrelrl.progress import Progress

FALLBACK_FILE = "fallback.pl"


def fallback_path() -> Path:
    """The shipped fallback r-actions (consulted after cloning)."""
    return domain_dir("krk") / FALLBACK_FILE


# --- traces ---------------------------------------------------------------------------------


def expert_traces(tb: Tablebase, games: int, seed: int) -> list[list[TracePly]]:
    """Traces of three experts of different quality (optimal, noisy-safe, heuristic), as a
    list of games; half of ``games`` optimal and a quarter for each weaker expert."""
    out: list[list[TracePly]] = []
    experts = [
        (OptimalExpert(tb), games - 2 * (games // 4)),
        (NoisyExpert(tb, eps=0.3, keep_win=True), games // 4),
        (HeuristicExpert(), games // 4),
    ]
    offset = 0
    for i, (expert, count) in enumerate(experts):
        if count <= 0:
            continue
        plies, _ = generate_traces(tb, expert, count, seed=seed * 10 + i)
        out.extend(split_games(plies, offset))
        offset += count
    return out


def split_games(plies: Iterable[TracePly], offset: int = 0) -> list[list[TracePly]]:
    """Group consecutive plies by game id (renumbered from ``offset``)."""
    games: list[list[TracePly]] = []
    last: int | None = None
    for p in plies:
        if p.game != last:
            games.append([])
            last = p.game
        games[-1].append(p)
    return games


def read_trace_games(paths: Sequence[str | Path]) -> list[list[TracePly]]:
    """Games from JSONL trace files (validated; errors name file and line)."""
    games: list[list[TracePly]] = []
    for path in paths:
        games.extend(split_games(read_traces(path)))
    return games


def with_optimal_ties(games: Sequence[Sequence[TracePly]], tb: Tablebase) -> list[list[TracePly]]:
    """The games with, after every white ply, one extra ply per other fastest-mating move of
    the tablebase expert in that position (expert ``optimal-tie``): cloning then sees every
    move the optimal expert would have been content with, not only the one it drew."""
    out: list[list[TracePly]] = []
    for game in games:
        g: list[TracePly] = []
        for p in game:
            g.append(p)
            if p.side != "w" or p.size != tb.n:
                continue
            for m in tb.best_white_moves(p.position):
                if m != p.move:
                    g.append(replace(p, move=m, expert="optimal-tie"))
        out.append(g)
    return out


# --- behavioural cloning and seeding ------------------------------------------------------


@dataclass
class CloneStats:
    """What cloning did."""

    frames: int = 0
    induced: int = 0
    covered: int = 0
    seconds: float = 0.0


def clone_games(
    domain: KRKDomain, games: Sequence[Sequence[TracePly]], source: str = "traces"
) -> CloneStats:
    """Algorithm 2 over the white plies: a new r-action for every uncovered frame.

    Coverage is checked with the signature index (fallback r-actions, ids from 900001, cover
    nothing, so cloning can continue after they are consulted); new clauses are asserted through
    ``krk:induce_new/4`` and appended to the learned file once at the end.
    """
    st = CloneStats()
    t0 = time.perf_counter()
    entries: list[str] = []
    for g, game in enumerate(games):
        for p in game:
            if p.side != "w":
                continue
            st.frames += 1
            s = position_term(p.position, p.size)
            m = move_term(p.move)
            _, app = domain.rstate_and_actions(KIND, s)
            if any(m in moves for i, moves in app.items() if i < FALLBACK_MIN_ID):
                st.covered += 1
                continue
            res = domain.prolog.query_once(
                qualified(domain.module, t("induce_new", s, m, Var("Id"), Var("T")))
            )
            assert res is not None
            domain.clear_cache()
            st.induced += 1
            entries.append(
                f"% r-action {res['Id']}, kind krk, from {source} game {g} ply {p.ply}"
                f" ({p.expert})\n{res['T']}"
            )
    if domain.learned is not None and entries:
        domain.learned.entries.extend(entries)
        domain.learned.save()
    st.seconds = time.perf_counter() - t0
    return st


def game_outcome(game: Sequence[TracePly]) -> str:
    """How a traced game ended: mate, stalemate, rook_captured or timeout."""
    last = game[-1]
    board = Board.of(last.size)
    if last.side == "b":
        return ROOK_CAPTURED if board.is_capture(last.position, last.move) else TIMEOUT
    after = board.apply(last.position, last.move)
    if not board.black_moves(after):
        return MATE if board.in_check(after) else STALEMATE
    return TIMEOUT


def seed_from_games(
    domain: KRKDomain,
    q: QTable,
    games: Sequence[Sequence[TracePly]],
    rewards: Rewards,
    *,
    alpha: float = 0.5,
    gamma: float = 0.95,
    sweeps: int = 3,
) -> int:
    """Q seeding: replay each expert game backwards through the Q-learning update.

    Returns the number of transitions used (those an r-action covers).
    """
    episodes: list[list[tuple[Any, int, float, Any, list[int]]]] = []
    for game in games:
        white = [p for p in game if p.side == "w"]
        if not white:
            continue
        outcome = game_outcome(game)
        ep = []
        for i, p in enumerate(white):
            s, app = domain.rstate_and_actions(KIND, position_term(p.position, p.size))
            m = move_term(p.move)
            ids = sorted(i_ for i_, moves in app.items() if m in moves)
            if not ids:
                continue
            last = i == len(white) - 1
            if last:
                r = rewards.step + (rewards.mate if outcome == MATE else rewards.fail)
                ep.append((s, ids[0], r, None, []))
            else:
                s2, app2 = domain.rstate_and_actions(
                    KIND, position_term(white[i + 1].position, p.size)
                )
                ep.append((s, ids[0], rewards.step, s2, sorted(app2)))
        episodes.append(ep)
    used = 0
    for _ in range(sweeps):
        for ep in episodes:
            for s, a, r, s2, ids2 in reversed(ep):
                target = r if s2 is None or not ids2 else r + gamma * q.max(s2, ids2)
                q[s, a] = q[s, a] + alpha * (target - q[s, a])
                used += 1
    return used // max(sweeps, 1)


def preference_seed(
    domain: KRKDomain,
    q: QTable,
    games: Sequence[Sequence[TracePly]],
    *,
    expert: str = "optimal",
    base: float = 50.0,
    scale: float = 50.0,
    fallback_value: float = -1.0,
) -> int:
    """Q seeding from the optimal expert's choices: for every (r-state, r-action) applicable
    in one of its frames, Q = base + scale * (chosen + 1/2) / (applicable + 1).

    An r-action the expert picks whenever it can gets close to base + scale; one it never
    picks decays towards base. Fallback r-actions (ids from 900001) get ``fallback_value``.
    Returns the number of expert frames used.
    """
    chosen: dict[tuple[Any, int], int] = {}
    avail: dict[tuple[Any, int], int] = {}
    frames = 0
    for game in games:
        for p in game:
            if p.side != "w" or p.expert != expert:
                continue
            frames += 1
            rs, app = domain.rstate_and_actions(KIND, position_term(p.position, p.size))
            app = offered(app, domain.last_resorts())
            m = move_term(p.move)
            for i, moves in app.items():
                key = (rs, i)
                avail[key] = avail.get(key, 0) + 1
                if m in moves:
                    chosen[key] = chosen.get(key, 0) + 1
    for key, v in avail.items():
        if key[1] >= FALLBACK_MIN_ID:
            q[key] = fallback_value
        else:
            q[key] = base + scale * (chosen.get(key, 0) + 0.5) / (v + 1.0)
    return frames


FALLBACK_MIN_ID = 900001

#: Wasted moves charged for a move that throws the win away (stalemate, rook lost).
LOSS = 30.0


def move_delta(tb: Tablebase, pos: Position, move: Move, loss: float) -> float:
    """White moves a move wastes against optimal defence (0 for an optimal move), from the
    tablebase; ``loss`` for a move that throws the win away (stalemate, rook lost)."""
    board = tb.board
    after = board.apply(pos, move)
    if not board.black_moves(after):
        return 0.0 if board.in_check(after) else loss
    d_after = tb.dtm(after)
    d0 = tb.dtm(pos)
    if d_after is None or d0 is None:
        return loss
    return float(d_after - (d0 - 1))


def r_action_wastes(
    tb: Tablebase, pos: Position, app: dict[int, list[Any]], loss: float
) -> dict[int, float]:
    """Per applicable r-action, the mean :func:`move_delta` of its instances in ``pos``
    (what a greedy policy that plays a uniformly chosen instance wastes there)."""
    deltas: dict[Any, float] = {}
    out: dict[int, float] = {}
    for i, moves in app.items():
        vals = []
        for m in moves:
            d = deltas.get(m)
            if d is None:
                d = move_delta(tb, pos, term_move(m), loss)
                deltas[m] = d
            vals.append(d)
        out[i] = float(np.mean(vals))
    return out


def quality_seed(
    domain: KRKDomain,
    q: QTable,
    games: Sequence[Sequence[TracePly]],
    tb: Tablebase,
    *,
    base: float = -60.0,
    scale: float = 50.0,
    loss: float = LOSS,
) -> int:
    """Q seeding from the tablebase expert's judgement of every applicable r-action.

    A greedy r-action policy plays a uniformly chosen instance of the r-action it picks, so
    what an r-action is worth in an r-state is the mean number of moves its instances waste
    (:func:`move_delta`). For every (r-state, r-action) offered in a white frame of the
    traces (every expert's frames: the weaker ones visit more varied positions),
    Q = base + scale / (1 + mean waste). The fallback is judged like any other r-action: in
    an r-state where its moves are good on the training board it is worth choosing, and on
    larger boards that is often where the learned r-actions' moves go wrong.
    Returns the number of frames used.
    """
    total: dict[tuple[Any, int], float] = {}
    count: dict[tuple[Any, int], int] = {}
    frames = 0
    seen: set[tuple[int, Position]] = set()
    for game in games:
        for p in game:
            if p.side != "w" or tb.n != p.size or (p.size, p.position) in seen:
                continue
            seen.add((p.size, p.position))
            frames += 1
            rs, app = domain.rstate_and_actions(KIND, position_term(p.position, p.size))
            app = offered(app, domain.last_resorts())
            for i, waste in r_action_wastes(tb, p.position, app, loss).items():
                key = (rs, i)
                total[key] = total.get(key, 0.0) + waste
                count[key] = count.get(key, 0) + 1
    for key, c in count.items():
        q[key] = base + scale / (1.0 + total[key] / c)
    return frames


def add_box_change_prior(
    domain: KRKDomain, q: QTable, squeeze_bonus: float, grow_penalty: float
) -> tuple[int, int]:
    """Add ``squeeze_bonus`` to the seeded Q of every r-action whose postcondition says the
    black king's box shrinks and subtract ``grow_penalty`` from every one whose postcondition
    says it grows; returns the numbers of pairs raised and lowered.

    On the training board a squeeze and a king approach are often about equally good
    (``pyrelrl krk aliasing`` lists where), and so is a check that lets the box grow to drive
    the black king from the centre; on larger boards, with a larger box, the squeeze is the
    better move and the check gives ground away. The prior breaks those near-ties towards
    what transfers.
    """

    def shift(value: str, delta: float) -> int:
        if not delta:
            return 0
        ids = domain.r_actions_with_post("box_change", value)
        keys = [key for key in q.values if key[1] in ids]
        for key in keys:
            q[key] = q[key] + delta
        return len(keys)

    return shift("shrinks", squeeze_bonus), shift("grows", -grow_penalty)


# --- evaluation -----------------------------------------------------------------------------


@dataclass
class EvalResult:
    """Greedy play from a set of won positions against a defence."""

    size: int
    positions: int
    mate_rate: float
    mean_moves_ratio: float | None
    max_moves: int | None
    draws: int
    timeouts: int
    stuck: int
    mean_moves: float | None
    mean_dtm: float | None
    r_states: int
    r_actions: int
    defence: str
    seconds: float
    weighted: bool = False
    extra: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class GameLog:
    """One greedy game: its start, white's moves with the r-state and r-action of each, how
    it ended (``mate``, ``stalemate``, ``rook_captured``, ``timeout`` or ``stuck``), and
    whether white avoided moving back into a position of the game (``avoid_revisits``)."""

    start: Position
    weight: int
    moves: list[tuple[Position, Move, Any, int]]
    outcome: str
    avoid_revisits: bool = True


@dataclass
class _RecordingAgent(RQLearning):
    """Greedy play that remembers the r-state and r-action behind every move."""

    picks: list[tuple[Any, int]] = field(default_factory=list)

    def start(self, s, ids, rng):  # type: ignore[no-untyped-def]
        return self._keep(s, super().start(s, ids, rng))

    def step(self, r, s2, ids2, done, rng):  # type: ignore[no-untyped-def]
        return self._keep(s2, super().step(r, s2, ids2, done, rng))

    def _keep(self, s: Any, a: int | None) -> int | None:
        if a is not None:
            self.picks.append((s, a))
        return a

    def game_log(
        self,
        start: Position,
        weight: int,
        plies: Sequence[tuple[Position, Move]],
        res: Any,
        avoid_revisits: bool,
    ) -> GameLog:
        """The game just played (and forget its picks)."""
        outcome = "stuck" if any(res.no_action.values()) else res.info.get("outcome", TIMEOUT)
        moves = [(p, m, s, a) for (p, m), (s, a) in zip(plies, self.picks, strict=True)]
        self.picks = []
        return GameLog(start, weight, moves, outcome, avoid_revisits)


def canonical_won_positions(tb: Tablebase) -> list[tuple[Position, int]]:
    """One won white-to-move position per symmetry class, with the class size."""
    board = tb.board
    n = tb.n
    seen: set[int] = set()
    out: list[tuple[Position, int]] = []
    for i in tb.won_white_indices():
        i = int(i)
        if i in seen:
            continue
        pos = board.position_at(i, "w")
        orbit = {board.index(transform_position(pos, n, s)) for s in range(8)}
        seen.update(orbit)
        out.append((pos, len(orbit)))
    return out


def eval_positions(tb: Tablebase, positions: str | int, seed: int) -> list[tuple[Position, int]]:
    """``"all"`` (symmetry classes, weighted) or K uniformly sampled won positions."""
    if positions == "all":
        return canonical_won_positions(tb)
    k = int(positions)
    if k < 1:
        raise InputError(f"--positions must be 'all' or a positive count, got {positions!r}")
    rng = np.random.default_rng([seed, 7])
    pool = tb.won_white_indices()
    pick = rng.choice(pool.size, size=min(k, pool.size), replace=False)
    return [(tb.board.position_at(int(pool[j]), "w"), 1) for j in sorted(pick.tolist())]


def evaluate(
    domain: KRKDomain,
    q: QTable,
    tb: Tablebase,
    *,
    positions: str | int = 1000,
    seed: int = 0,
    defence: str = "optimal",
    max_moves: int = 50,
    progress: bool = False,
    starts: list[tuple[Position, int]] | None = None,
    avoid_revisits: bool = True,
    record: list[GameLog] | None = None,
) -> EvalResult:
    """Play the greedy policy of ``q`` (uniform among an r-action's moves) from won starts.

    With ``record``, one :class:`GameLog` per game is appended to it.

    With ``avoid_revisits`` white never plays a move back into a position of the same game
    while the applicable r-actions offer another one.
    """
    t0 = time.perf_counter()
    starts = starts if starts is not None else eval_positions(tb, positions, seed)
    env = KRKEnv(tb, defence=defence, max_moves=max_moves)
    agent = RQLearning(q=q, epsilon=0.0) if record is None else _RecordingAgent(q=q, epsilon=0.0)
    agent.learning = False
    total_w = mates_w = draws = timeouts = stuck = 0
    ratios: list[tuple[float, int]] = []
    moves_l: list[tuple[int, int]] = []
    dtms: list[tuple[int, int]] = []
    max_m = 0
    seen: set[Any] = set()
    bar = Progress(len(starts), f"eval {tb.n}x{tb.n}", enabled=progress)
    for j, (pos, w) in enumerate(starts):
        env.next_start = pos
        res = run_episode(
            env,
            domain,
            {KIND: agent},
            episode_rng(seed, j),
            seed=episode_seed(seed, j),
            no_action_reward=0.0,
            avoid_revisits=avoid_revisits,
        )
        total_w += w
        info = res.info
        if isinstance(agent, _RecordingAgent) and record is not None:
            white = [(p.position, p.move) for p in env.game.history if p.position.stm == "w"]
            record.append(agent.game_log(pos, w, white, res, avoid_revisits))
        if res.no_action[KIND]:
            stuck += w
        elif info.get("outcome") == MATE:
            mates_w += w
            ratios.append((info["moves"] / max(info["dtm"], 1), w))
            moves_l.append((info["moves"], w))
            dtms.append((info["dtm"], w))
            max_m = max(max_m, info["moves"])
        elif info.get("outcome") in (STALEMATE, ROOK_CAPTURED):
            draws += w
        else:
            timeouts += w
        bar.update(1, mate=mates_w / total_w)
    bar.close()
    for s, _ in q.values:
        seen.add(s)

    def wmean(xs: list[tuple[float, int]]) -> float | None:
        tw = sum(w for _, w in xs)
        return None if tw == 0 else sum(x * w for x, w in xs) / tw

    ids = domain.r_action_ids(KIND)
    return EvalResult(
        size=tb.n,
        positions=total_w,
        mate_rate=mates_w / max(total_w, 1),
        mean_moves_ratio=wmean(ratios),
        max_moves=max_m if moves_l else None,
        draws=draws,
        timeouts=timeouts,
        stuck=stuck,
        mean_moves=wmean(moves_l),
        mean_dtm=wmean(dtms),
        r_states=len(seen),
        r_actions=len(ids),
        defence=defence,
        seconds=time.perf_counter() - t0,
        weighted=positions == "all",
        extra={"games": len(starts), "avoid_revisits": avoid_revisits},
    )


# --- training -------------------------------------------------------------------------------


@dataclass
class TrainConfig:
    """Everything a KRK training run depends on (all of it is recorded with the policy)."""

    size: int = 8
    episodes: int = 3000
    seed: int = 0
    trace_games: int = 2000
    algorithm: str = "qlambda"
    alpha0: float = 0.1
    alpha_min: float = 0.02
    epsilon0: float = 0.1
    epsilon_min: float = 0.0
    gamma: float = 0.95
    lam: float = 0.8
    seed_sweeps: int = 3
    # "quality": the tablebase's mean waste of each applicable r-action's instances;
    # "preference": how often the optimal expert chose it; "returns": replayed traces.
    seed_mode: str = "quality"
    # Pessimistic seed (below the returns of a mate): RL raises what works instead of
    # abandoning the experts' choices for unexplored r-actions.
    seed_base: float = -60.0
    seed_scale: float = 50.0
    # Added to the seeded Q of r-actions that shrink the black king's box, and subtracted
    # from those that let it grow: breaks the training board's near-ties towards what
    # transfers (ten training seeds, 12x12 mean: 78.6% with neither, 84.0% with the bonus
    # alone, 88.2% with both; see domains/krk/README.md).
    squeeze_bonus: float = 2.0
    grow_penalty: float = 2.0
    q_init: float = -1.0
    eval_every: int = 2000
    eval_positions: int = 300
    checkpoint_every: int = 1000
    max_moves: int = 50
    defence: str = "optimal"
    fallback: bool = True
    # Clone every fastest-mating move of each traced position, not only the one played.
    clone_ties: bool = True
    # Never move back into a position of the same game while another move is on offer.
    avoid_revisits: bool = True
    trace_files: list[str] = field(default_factory=list)

    def schedule(self, episode: int) -> tuple[float, float]:
        """(alpha, epsilon) for ``episode``: alpha linear, epsilon quadratic to its floor."""
        frac = episode / max(self.episodes, 1)
        alpha = max(self.alpha_min, self.alpha0 * (1.0 - frac))
        eps = max(self.epsilon_min, self.epsilon0 * (1.0 - frac) ** 2)
        return alpha, eps


@dataclass
class TrainReport:
    """Summary of a training run."""

    config: dict[str, Any]
    clone: dict[str, Any]
    seeded_transitions: int
    episodes: int
    train_seconds: float
    total_seconds: float
    curve: list[dict[str, Any]]
    prolog_calls: int
    resumed_from: int = 0


def make_domain(out_dir: Path | None, *, fresh: bool = True, prolog: Any = None) -> KRKDomain:
    """The krk domain with its learned file in ``out_dir`` (cleared when ``fresh``)."""
    learned = None
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
        learned = out_dir / LEARNED_FILE
        if fresh and learned.exists():
            learned.unlink()
    return KRKDomain(prolog=prolog or get_prolog(), learned=learned)


def _agent(cfg: TrainConfig, q: QTable) -> RQLearning | WatkinsQLambda:
    if cfg.algorithm == "qlambda":
        return WatkinsQLambda(
            q=q, alpha=cfg.alpha0, gamma=cfg.gamma, epsilon=cfg.epsilon0, lam=cfg.lam
        )
    if cfg.algorithm == "q":
        return RQLearning(q=q, alpha=cfg.alpha0, gamma=cfg.gamma, epsilon=cfg.epsilon0)
    raise InputError(f"algorithm must be 'q' or 'qlambda', got {cfg.algorithm!r}")


def train_krk(
    cfg: TrainConfig,
    out_dir: str | Path,
    *,
    resume: bool = False,
    progress: bool = True,
    tb: Tablebase | None = None,
    log: Callable[[str], None] | None = None,
    stop_at: int | None = None,
) -> tuple[KRKDomain, QTable, TrainReport]:
    """BC from expert traces, Q seeding, then rQ-learning / Q(lambda); writes the policy.

    ``out_dir`` receives ``learned.pl``, ``policy.pl``, ``qtable.json``, ``train.json`` and
    checkpoints (``checkpoints/``); with ``resume`` the newest checkpoint is continued.
    ``stop_at`` ends the run early after that episode (as an interruption would).
    """
    say = log or (lambda _m: None)
    t_all = time.perf_counter()
    out = Path(out_dir)
    tb = tb or Tablebase.load_or_build(cfg.size)
    rewards = Rewards()
    ck_dir = out / "checkpoints"
    state = load_checkpoint(ck_dir) if resume else None
    if state is not None:
        check_resumable(state, cfg.seed, {KIND}, ck_dir)
    domain = make_domain(out, fresh=True)
    games = (
        read_trace_games(cfg.trace_files)
        if cfg.trace_files
        else expert_traces(tb, cfg.trace_games, cfg.seed)
    )
    if cfg.clone_ties:
        games = with_optimal_ties(games, tb)
    st = clone_games(domain, games, "expert traces")
    say(f"cloned {st.frames} white moves -> {st.induced} r-actions in {st.seconds:.1f}s")
    if cfg.fallback:
        domain.consult_extra(fallback_path())
    # Unseen pairs must rank below every seeded one, whatever the seed's level.
    q = QTable(
        min(cfg.q_init, cfg.seed_base - 2.0)
        if cfg.seed_mode in ("preference", "quality")
        else cfg.q_init
    )
    if cfg.seed_mode == "returns":
        seeded = seed_from_games(domain, q, games, rewards, gamma=cfg.gamma, sweeps=cfg.seed_sweeps)
    elif cfg.seed_mode == "quality":
        seeded = quality_seed(
            domain,
            q,
            games,
            tb,
            base=cfg.seed_base,
            scale=cfg.seed_scale,
        )
    elif cfg.seed_mode == "preference":
        seeded = preference_seed(
            domain,
            q,
            games,
            base=cfg.seed_base,
            scale=cfg.seed_scale,
            fallback_value=cfg.seed_base - 1.0,
        )
    else:
        raise InputError(
            f"seed_mode must be 'returns', 'preference' or 'quality', got {cfg.seed_mode!r}"
        )
    add_box_change_prior(domain, q, cfg.squeeze_bonus, cfg.grow_penalty)
    curve: list[dict[str, Any]] = []
    start = 0
    if state is not None:
        q = QTable.from_json(state["tables"][KIND])
        curve = list(state.get("curve", []))
        start = int(state["episode"])
        say(f"resumed from episode {start}")
    agent = _agent(cfg, q)
    env = KRKEnv(tb, defence=cfg.defence, max_moves=cfg.max_moves, rewards=rewards)
    eval_starts = eval_positions(tb, cfg.eval_positions, cfg.seed + 1)
    if start == 0 and cfg.eval_every > 0:
        curve.append(_curve_point(domain, q, tb, eval_starts, 0, cfg))
    bar = Progress(cfg.episodes, "training krk", enabled=progress, start=start)
    recent: list[float] = []
    t0 = time.perf_counter()
    last = cfg.episodes if stop_at is None else min(stop_at, cfg.episodes)
    for ep in range(start, last):
        agent.alpha, agent.epsilon = cfg.schedule(ep)
        res = run_episode(
            env,
            domain,
            {KIND: agent},
            episode_rng(cfg.seed, ep),
            seed=episode_seed(cfg.seed, ep),
            no_action_reward=rewards.fail,
            avoid_revisits=cfg.avoid_revisits,
        )
        recent = (recent + [1.0 if res.info.get("mate") else 0.0])[-200:]
        bar.update(1, mate=float(np.mean(recent)))
        done = ep + 1
        if cfg.eval_every > 0 and done % cfg.eval_every == 0:
            curve.append(_curve_point(domain, q, tb, eval_starts, done, cfg))
            say(f"episode {done}: greedy mate rate {curve[-1]['mate_rate']:.3f}")
        if done % cfg.checkpoint_every == 0 or done in (cfg.episodes, last):
            save_checkpoint(
                ck_dir,
                {"episode": done, "seed": cfg.seed, "tables": {KIND: q.to_json()}, "curve": curve},
            )
    bar.close()
    train_s = time.perf_counter() - t0
    export_policy(domain, {KIND: q}, out)
    report = TrainReport(
        config=asdict(cfg),
        clone=asdict(st),
        seeded_transitions=seeded,
        episodes=cfg.episodes,
        train_seconds=train_s,
        total_seconds=time.perf_counter() - t_all,
        curve=curve,
        prolog_calls=domain.calls,
        resumed_from=start,
    )
    atomic_write_text(out / "train.json", json.dumps(asdict(report), indent=1))
    return domain, q, report


def _curve_point(
    domain: KRKDomain,
    q: QTable,
    tb: Tablebase,
    starts: list[tuple[Position, int]],
    episode: int,
    cfg: TrainConfig,
) -> dict[str, Any]:
    r = evaluate(
        domain,
        q,
        tb,
        starts=starts,
        seed=cfg.seed + 2,
        max_moves=cfg.max_moves,
        avoid_revisits=cfg.avoid_revisits,
    )
    return {"episode": episode, "mate_rate": r.mate_rate, "ratio": r.mean_moves_ratio}


def load_policy(policy_dir: str | Path, *, fallback: bool = True) -> tuple[KRKDomain, QTable]:
    """The domain with a trained policy folder's learned r-actions, and its Q-table."""
    from pyrelrl.learn.export import load_tables

    folder = Path(policy_dir)
    if not (folder / LEARNED_FILE).is_file():
        raise InputError(f"no {LEARNED_FILE} in the policy folder", folder)
    try:
        tables = load_tables(folder)
    except FileNotFoundError as e:
        raise InputError("no qtable.json in the policy folder", folder) from e
    except (ValueError, KeyError) as e:
        raise InputError(f"unreadable qtable.json ({e})", folder / "qtable.json") from e
    domain = KRKDomain(prolog=get_prolog())
    domain.attach_learned(folder / LEARNED_FILE)
    if fallback:
        domain.consult_extra(fallback_path())
    if KIND not in tables:
        raise InputError("qtable.json has no krk table", folder / "qtable.json")
    return domain, tables[KIND]


# --- flat baseline --------------------------------------------------------------------------


class FlatQ:
    """Tabular Q-learning over ground (position index, move) pairs, pure Python."""

    def __init__(
        self,
        tb: Tablebase,
        *,
        alpha: float = 0.1,
        gamma: float = 0.95,
        epsilon: float = 0.1,
        q_init: float = -1.0,
    ) -> None:
        self.tb = tb
        self.board = tb.board
        self.q: dict[int, dict[Move, float]] = {}
        self.alpha, self.gamma, self.epsilon, self.q_init = alpha, gamma, epsilon, q_init

    def _row(self, pos: Position) -> dict[Move, float]:
        key = self.board.index(pos)
        row = self.q.get(key)
        if row is None:
            row = {m: self.q_init for m in self.board.white_moves(pos)}
            self.q[key] = row
        return row

    def _choose(self, row: dict[Move, float], rng: np.random.Generator, eps: float) -> Move:
        moves = list(row)
        if eps > 0 and rng.random() < eps:
            return moves[int(rng.integers(len(moves)))]
        best = max(row.values())
        tied = [m for m in moves if row[m] == best]
        return tied[int(rng.integers(len(tied)))]

    def episode(
        self,
        start: Position | None,
        seed: int,
        *,
        learn: bool = True,
        max_moves: int = 50,
        defence: str = "optimal",
        rewards: Rewards | None = None,
    ) -> dict[str, Any]:
        """One episode (learning or greedy)."""
        from pyrelrl.krk.game import KRKGame

        r = rewards or Rewards()
        rng = np.random.default_rng(seed)
        game = KRKGame(self.tb.n, self.tb, defence=defence, max_moves=max_moves, rng=rng)
        pos = game.reset(start)
        eps = self.epsilon if learn else 0.0
        while True:
            row = self._row(pos)
            m = self._choose(row, rng, eps)
            outcome = game.play_white(m)
            if outcome == "ongoing":
                assert game.position is not None
                pos2 = game.position
                target = r.step + self.gamma * max(self._row(pos2).values())
                if learn:
                    row[m] += self.alpha * (target - row[m])
                pos = pos2
                continue
            reward = r.step + (r.mate if outcome == MATE else r.fail)
            if learn:
                row[m] += self.alpha * (reward - row[m])
            return {"outcome": outcome, "moves": game.white_moves_made, "dtm": game.start_dtm}

    def evaluate(self, starts: list[tuple[Position, int]], seed: int) -> float:
        """Greedy mate rate over ``starts``."""
        mates = 0
        for j, (pos, _) in enumerate(starts):
            if self.episode(pos, episode_seed(seed, j), learn=False)["outcome"] == MATE:
                mates += 1
        return mates / max(len(starts), 1)


def positions_of(tb: Tablebase, starts: Sequence[tuple[Position, int]]) -> list[Term]:
    """State terms of start positions (for consistency checks)."""
    return [position_term(p, tb.n) for p, _ in starts]
