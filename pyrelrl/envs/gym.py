"""A Gymnasium environment over the kinds of a relational domain, with action masks.

Observation: the multi-hot vector of the r-state over the declared feature values
(``feature_value/2``) of every driven kind's features (a feature shared by two kinds counts
once). Action: for one kind an index into its r-action ids (``Discrete``); for several, one
such index per kind (``MultiDiscrete``, the flight's two controllers). The ids are those that
exist when the environment is made, so they are stable across episodes.

Masks: what the tabular learners are offered (:func:`pyrelrl.learn.loop.offered`: last
resorts only when nothing else applies; with ``avoid_revisits`` no instance that leads back
while another does not). ``info["action_mask"]`` is int8, as ``Discrete.sample(mask=...)``
wants (for several kinds a tuple of one int8 array per kind, as ``MultiDiscrete.sample``
wants); :meth:`RelationalGymEnv.action_masks` is the flat bool concatenation that
sb3-contrib's MaskablePPO reads. A masked-out action is never replaced by another: it ends
the episode with ``no_action_reward`` and ``info["invalid_action"] = True``; so does a step
after which a driven kind has no r-action (as in :func:`pyrelrl.learn.loop.run_episode`).
The chosen r-action's ground instantiation is drawn uniformly, as in rQ-learning.

The reward is the environment's, summed over the driven kinds when it is given per kind.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from pyrelrl.engine import Term, Var, t
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.loop import RelationalEnv, choose_instance, offered

RESET_TRIES = 100
"""Random starts drawn before giving up on one where every driven kind has an r-action."""


class NoActionAtStart(ValueError):
    """The start given in ``reset(options={"start": ...})`` is an r-state where no r-action
    applies: the episode cannot begin (an evaluation counts it as a failure)."""


class RelationalGymEnv(gymnasium.Env):
    """Gymnasium ``Env`` driving ``kinds`` (default: all of ``env.kinds`` not in ``others``);
    other kinds act through the controllers of ``others`` (state term -> primitive action).
    ``on_close`` runs once at :meth:`close` (e.g. releasing the policy that owns ``domain``)."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        env: RelationalEnv,
        domain: Domain,
        kinds: str | Sequence[str] | None = None,
        *,
        others: Mapping[str, Callable[[Any], Any]] | None = None,
        no_action_reward: float = -10.0,
        avoid_revisits: bool = False,
        on_close: Callable[[], None] | None = None,
    ) -> None:
        self.env = env
        self.domain = domain
        self.others = dict(others or {})
        if kinds is None:
            kinds = [k for k in env.kinds if k not in self.others]
        self.kinds = (kinds,) if isinstance(kinds, str) else tuple(kinds)
        missing = set(env.kinds) - set(self.kinds) - set(self.others)
        if missing:
            raise ValueError(f"no controller given for kinds {sorted(missing)}")
        if avoid_revisits and not callable(getattr(env, "revisits", None)):
            raise TypeError(f"avoid_revisits needs an env with revisits(), not {type(env)}")
        self.no_action_reward = no_action_reward
        self.avoid_revisits = avoid_revisits
        self._on_close = on_close
        self.vocab = self._vocabulary()
        self._index = {atom: i for i, atom in enumerate(self.vocab)}
        self.ids = {k: domain.r_action_ids(k) for k in self.kinds}
        for k, ids in self.ids.items():
            if not ids:
                raise ValueError(f"kind {k} has no r-actions yet (clone traces first)")
        self._pos = {k: {rid: i for i, rid in enumerate(ids)} for k, ids in self.ids.items()}
        sizes = [len(self.ids[k]) for k in self.kinds]
        self.observation_space = spaces.MultiBinary(len(self.vocab))
        self.action_space: spaces.Space[Any] = (
            spaces.Discrete(sizes[0]) if len(sizes) == 1 else spaces.MultiDiscrete(sizes)
        )
        self._state: Any = None
        self._offer: dict[str, dict[int, list[Any]]] = {}
        self._masks: dict[str, np.ndarray] = {}

    def _vocabulary(self) -> list[Term]:
        vocab: list[Term] = []
        seen: set[str] = set()
        for kind in self.kinds:
            for feature in self.domain.features(kind):
                if feature in seen:
                    continue
                seen.add(feature)
                rows = self.domain.prolog.query_all(
                    t("feature_value", feature, Var("V")), module=self.domain.module
                )
                if not rows:
                    raise ValueError(
                        f"feature {feature} of kind {kind} declares no feature_value/2"
                    )
                vocab += [Term(feature, r["V"]) for r in rows]
        return vocab

    # -- observation and masks -------------------------------------------------------------
    def _observe(self, state: Any) -> np.ndarray:
        obs = np.zeros(len(self.vocab), dtype=np.int8)
        last = self.domain.last_resorts()
        for kind in self.kinds:
            rstate, app = self.domain.rstate_and_actions(kind, state)
            for atom in rstate:
                obs[self._index[atom]] = 1
            offer = offered(app, last, self._revisits(kind))
            self._offer[kind] = offer
            mask = np.zeros(len(self.ids[kind]), dtype=np.int8)
            for rid in offer:
                pos = self._pos[kind].get(rid)
                if pos is not None:  # an r-action made after this view is never offered
                    mask[pos] = 1
            self._masks[kind] = mask
        return obs

    def _revisits(self, kind: str) -> Callable[[Any], bool] | None:
        if not self.avoid_revisits:
            return None
        env: Any = self.env
        return lambda action: bool(env.revisits(kind, action))

    def _mask_info(self) -> np.ndarray | tuple[np.ndarray, ...]:
        masks = tuple(self._masks[k].copy() for k in self.kinds)
        return masks[0] if len(masks) == 1 else masks

    def _stuck(self) -> bool:
        return any(not m.any() for m in self._masks.values())

    def action_masks(self) -> np.ndarray:
        """The valid actions as one flat bool array (each kind's ids in turn)."""
        return np.concatenate([self._masks[k] for k in self.kinds]).astype(bool)

    def _closed_masks(self) -> np.ndarray | tuple[np.ndarray, ...]:
        for k in self.kinds:
            self._masks[k] = np.zeros(len(self.ids[k]), dtype=np.int8)
        return self._mask_info()

    # -- Gymnasium -------------------------------------------------------------------------
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """A start where every driven kind has an r-action: ``options["start"]`` (an error
        if none applies there) or a random one (redrawn up to :data:`RESET_TRIES` times)."""
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(2**31)) if seed is None else seed
        for _ in range(RESET_TRIES):
            if options:
                self._state, info = self.env.reset(seed=episode_seed, options=options)
            else:
                self._state, info = self.env.reset(seed=episode_seed)
            obs = self._observe(self._state)
            if not self._stuck():
                return obs, {**info, "action_mask": self._mask_info()}
            if options and "start" in options:
                raise NoActionAtStart(f"no r-action applies at the start {options['start']!r}")
            episode_seed = int(self.np_random.integers(2**31))
        raise RuntimeError(f"no start with an r-action for every kind in {RESET_TRIES} draws")

    def _chosen(self, action: Any) -> dict[str, int] | None:
        picks = [int(action)] if len(self.kinds) == 1 else [int(a) for a in np.ravel(action)]
        chosen = {}
        for kind, i in zip(self.kinds, picks, strict=True):
            if not 0 <= i < len(self.ids[kind]) or not self._masks[kind][i]:
                return None
            chosen[kind] = self.ids[kind][i]
        return chosen

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        empty = np.zeros(len(self.vocab), dtype=np.int8)
        chosen = self._chosen(action)
        if chosen is None:
            info = {"invalid_action": True, "action_mask": self._closed_masks()}
            return empty, self.no_action_reward, True, False, info
        actions = {
            k: choose_instance(self._offer[k][rid], self.np_random) for k, rid in chosen.items()
        }
        for k, controller in self.others.items():
            actions[k] = controller(self._state)
        self._state, reward, terminated, truncated, info = self.env.step(actions)
        if isinstance(reward, Mapping):
            r = float(sum(float(reward[k]) for k in self.kinds))
        else:
            r = float(reward)
        if terminated:
            return empty, r, True, truncated, {**info, "action_mask": self._closed_masks()}
        obs = self._observe(self._state)
        if self._stuck():
            r += self.no_action_reward
            return obs, r, True, truncated, {**info, "action_mask": self._closed_masks()}
        return obs, r, False, truncated, {**info, "action_mask": self._mask_info()}

    def close(self) -> None:
        if self._on_close is not None:
            on_close, self._on_close = self._on_close, None
            on_close()
        super().close()
