"""The strict training configuration: errors name file, key and line; round trips; digests."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from pyrelrl.errors import ConfigError
from pyrelrl.learn.config import (
    ReturnsParams,
    RunConfig,
    Schema,
    config_from_table,
    load_config,
    parse_override,
)
from pyrelrl.learn.schema import Locator, to_toml


@dataclasses.dataclass(frozen=True)
class Env:
    size: int = dataclasses.field(default=6, metadata={"min": 2})
    kinds: tuple[str, ...] = ("nav",)
    mode: str = dataclasses.field(default="a", metadata={"choices": ("a", "b")})


SCHEMA = Schema(sections={"environment": Env})

GOOD = """\
domain = "toy"
seed = 3

[learning]
algorithm = "qlambda"
alpha = 0.2
epsilon_power = 2

[agents.nav]
epsilon = 0.05

[seeding]
strategy = "returns"
sweeps = 3
[seeding.post_bonus]
progress = { closer = 2.0, farther = -2 }

[training]
episodes = 40

[environment]
size = 5
"""


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "train.toml"
    path.write_text(text, encoding="utf-8")
    return path


def load(path: Path, *overrides: str) -> RunConfig:
    return load_config(path, lambda _name: SCHEMA, [parse_override(o) for o in overrides])


def test_a_good_file_validates_with_defaults_filled_in(tmp_path):
    cfg = load(write(tmp_path, GOOD))
    assert cfg.seed == 3 and cfg.learning.algorithm == "qlambda"
    assert cfg.learning.epsilon_power == 2.0 and isinstance(cfg.learning.epsilon_power, float)
    assert cfg.learning.gamma == 0.9  # a default
    assert cfg.learning_for("nav").epsilon == 0.05 and cfg.learning_for("nav").alpha == 0.2
    assert cfg.learning_for("other").epsilon == 0.1
    assert cfg.seeding.params == ReturnsParams(sweeps=3)
    assert cfg.seeding.post_bonus == {"progress": {"closer": 2.0, "farther": -2.0}}
    assert cfg.section("environment") == Env(size=5)


@pytest.mark.parametrize(
    ("replace", "by", "message", "line"),
    [
        ("episodes = 40", "episodez = 40", "unknown key 'training.episodez'", 19),
        ("episodes = 40", 'episodes = "many"', "key 'training.episodes' must be an integer", 19),
        ("size = 5", "size = 1", "key 'environment.size' must be >= 2", 22),
        ('algorithm = "qlambda"', 'algorithm = "dqn"', "must be one of q, sarsa, qlambda", 5),
        ("sweeps = 3", "sweps = 3", "unknown key 'seeding.sweps'", 14),
        ("epsilon = 0.05", "epsilon = 1.5", "key 'agents.nav.epsilon' must be <= 1.0", 10),
        ("farther = -2", 'farther = "x"', "seeding.post_bonus.progress.farther' must be a", 16),
        ('strategy = "returns"', 'strategy = "magic"', "key 'seeding.strategy' must be one of", 13),
        ("seed = 3", "sead = 3", "unknown key 'sead'", 2),
    ],
)
def test_bad_values_name_the_file_the_key_and_its_line(tmp_path, replace, by, message, line):
    path = write(tmp_path, GOOD.replace(replace, by))
    with pytest.raises(ConfigError) as info:
        load(path)
    assert message in str(info.value)
    assert str(info.value).startswith(f"{path}:{line}: ")


def test_a_toml_syntax_error_names_its_line(tmp_path):
    path = write(tmp_path, GOOD.replace("size = 5", "size = = 5"))
    with pytest.raises(ConfigError, match=rf"^{path}:22: invalid TOML"):
        load(path)


def test_missing_domain_is_an_error(tmp_path):
    with pytest.raises(ConfigError, match="missing key 'domain'"):
        load(write(tmp_path, GOOD.replace('domain = "toy"', "")))


def test_overrides_are_validated_like_the_file(tmp_path):
    path = write(tmp_path, GOOD)
    cfg = load(path, "training.episodes=7", "environment.mode=b", "seed=11")
    assert cfg.training.episodes == 7 and cfg.section("environment").mode == "b"
    assert cfg.seed == 11
    with pytest.raises(ConfigError, match="key 'environment.mode' must be one of a, b"):
        load(path, "environment.mode=c")
    with pytest.raises(ConfigError, match="--set expects section.key=value"):
        parse_override("training.episodes")


def test_the_resolved_toml_reads_back_to_the_same_config_and_digest(tmp_path):
    cfg = load(write(tmp_path, GOOD))
    again = load(write(tmp_path, cfg.to_toml()))
    assert again == cfg
    assert again.digest() == cfg.digest()


def test_the_digest_ignores_only_what_does_not_change_the_run(tmp_path):
    cfg = load(write(tmp_path, GOOD))
    same = dataclasses.replace(
        cfg,
        name="other",
        description="words",
        training=dataclasses.replace(cfg.training, checkpoint_every=7),
    )
    assert same.digest() == cfg.digest()
    other = load(write(tmp_path, GOOD), "training.episodes=41", "agents.nav.gamma=0.5")
    assert other.digest() != cfg.digest()
    assert cfg.differences(other) == ["agents.nav.gamma", "training.episodes"]


def test_config_from_table_validates_without_a_file():
    cfg = config_from_table({"domain": "toy", "environment": {"size": 3}}, SCHEMA)
    assert cfg.section("environment").size == 3
    with pytest.raises(ConfigError, match=r"^<config>: unknown key 'environment.x'"):
        config_from_table({"domain": "toy", "environment": {"x": 3}}, SCHEMA)


def test_locator_finds_dotted_inline_and_header_keys():
    loc = Locator("a = 1\n[b]\nc.d = 2\ne = { f = 3 }\n[[g]]\nh = 4\n")
    assert loc.line(("a",)) == 1
    assert loc.line(("b", "c", "d")) == 3
    assert loc.line(("b", "e", "f")) == 4
    assert loc.line(("g", "h")) == 6
    assert loc.line(("b", "missing")) == 2  # the enclosing table's header


def test_to_toml_writes_nested_tables_and_special_values():
    text = to_toml({"a": 1.5, "s": 'say "hi"', "t": {"x": [1, 2], "u": {"v": True}}, "e": {}})
    import tomllib

    assert tomllib.loads(text) == {
        "a": 1.5,
        "s": 'say "hi"',
        "t": {"x": [1, 2], "u": {"v": True}},
        "e": {},
    }
