"""YAML run configuration -> validated, frozen config objects.

Unknown keys, wrong types and out-of-range values are errors that name the file
and the key path.  ``--set key.path=value`` overrides any field before
validation.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import AfterValidator, Field, PrivateAttr, ValidationError, model_validator

from luxogp import registry
from luxogp.config.export import ExportConfig
from luxogp.config.interactive import InteractiveConfig
from luxogp.core.files import AliasBomb, load_yaml, read_user_text
from luxogp.core.schema import (
    MAX_CASE_TIME,
    MAX_GOAL,
    Count,
    Probability,
    Quantity,
    Seconds,
    Section,
    Weight,
    describe,
    first_error,
    key_path,
    shown,
    span,
    suggest_key,
)
from luxogp.errors import ConfigError


def registered(reg: registry.Registry) -> AfterValidator:
    """A config string that must name a plugin of ``reg`` (unknown: the known ones and a did-you-mean)."""
    return AfterValidator(reg.check)


def checked_params(model, params: dict[str, Any], where: str, owner: str) -> dict[str, Any]:
    """``params`` validated against a plugin's own model, its defaults filled in; a ValueError in one line
    (``task.params.side_rang: unknown key (did you mean 'task.params.side_range'?) (task 'reach_aside')``)."""
    try:
        return model.model_validate(params).model_dump(mode="python")
    except ValidationError as exc:
        err = first_error(exc.errors())
        loc = key_path(err["loc"], params)
        if err["type"] == "extra_forbidden":
            hint = suggest_key(model, loc)
            what = "unknown key" + (f" (did you mean '{where}.{hint}'?)" if hint else "")
        else:
            what = err["msg"].removeprefix("Value error, ")
        raise ValueError(f"{where}.{'.'.join(loc)}: {what} ({owner})") from None


def plugin_params(reg: registry.Registry, name: str, params: dict[str, Any], where: str) -> dict[str, Any]:
    """A plugin's ``*_params`` checked against its own model (:meth:`luxogp.registry.Entry.params_model`)."""
    try:
        model = reg.entry(name).params_model()
    except registry.RegistryError as exc:
        raise ValueError(exc.message) from None
    if model is None:
        if params:
            raise ValueError(f"{where}: {reg.singular} '{name}' takes no params (got {', '.join(map(str, params))})")
        return {}
    return checked_params(model, params, where, f"{reg.singular} '{name}'")


def own_params(field: str, reg: registry.Registry, owner: str, where: str):
    """A section's validator that checks its ``field`` against the model of the plugin its ``owner`` field names."""

    def check(self):
        object.__setattr__(self, field, plugin_params(reg, getattr(self, owner), getattr(self, field), where))
        return self

    check.__name__ = f"_own_{field}"
    return model_validator(mode="after")(check)


#: hop's settings that were ``task.*`` keys before they became its own (``task.params``): still read there
MOVED_TO_PARAMS = ("goal_sensor", "end_on_fall", "pace")


class TaskConfig(Section):
    name: Annotated[str, registered(registry.tasks)] = "hop"
    duration: Quantity(0.01, MAX_CASE_TIME, "s") = 3.0
    hit_tolerance: Quantity(0.0001, 1.0, "m") = 0.015
    # s the case runs on after the allotment, the controller still acting: the final distance
    # and pose are read at its end (hits count only within the allotment)
    rest_time: Seconds = 0.0
    # the task's own parameters, checked against its model (``Task.Params``, a pydantic model)
    params: dict[str, Any] = Field(default_factory=dict)
    # style terms added to the task's own (luxogp.tasks.TermSet: hop_flight's chatter and shuffle can be
    # added to any built-in task), and their term sets' parameters
    terms: list[str] = Field(default_factory=list)
    term_params: dict[str, Any] = Field(default_factory=dict)

    @model_validator(mode="before")
    @classmethod
    def _moved_to_params(cls, data: Any) -> Any:
        """``task.pace``, ``task.goal_sensor`` and ``task.end_on_fall`` as configs and controller files written
        before they became hop's own parameters give them: read as ``task.params.<key>``."""
        if not isinstance(data, dict) or not any(k in data for k in MOVED_TO_PARAMS):
            return data
        data, params = dict(data), data.get("params")
        params = dict(params) if isinstance(params, dict) else ({} if params is None else params)
        if not isinstance(params, dict):
            return data  # the field's own check says what is wrong with it
        for key in MOVED_TO_PARAMS:
            if key in data:
                value = data.pop(key)
                if key in params and params[key] != value:
                    raise ValueError(f"task.{key} and task.params.{key} differ ({value!r}, {params[key]!r}): "
                                     f"give it once, as task.params.{key}")
                params[key] = value
        data["params"] = params
        return data

    @model_validator(mode="after")
    def _task_params(self) -> TaskConfig:
        if self.case_time > MAX_CASE_TIME:
            raise ValueError(f"task.duration + task.rest_time: {shown(self.case_time)} s is longer than the "
                             f"{shown(MAX_CASE_TIME)} s a fitness case may last")
        try:
            task = registry.tasks.get(self.name)  # a luxogp.tasks.Task subclass (the registry checks it)
        except registry.RegistryError as exc:
            raise ValueError(exc.message) from None
        fields = task.Params.model_fields if task.Params is not None else {}
        for key in MOVED_TO_PARAMS:  # hop's own settings, on a task not built on hop: say so, not "unknown key"
            if key in self.params and key not in fields:
                raise ValueError(f"task.params.{key}: task '{self.name}' does not read it (a setting of hop and "
                                 f"the tasks built on it)")
        if task.Params is None and self.params:
            raise ValueError(f"task.params: task '{self.name}' takes no params "
                             f"(got {', '.join(map(str, self.params))})")
        if task.Params is not None:
            object.__setattr__(self, "params", checked_params(task.Params, self.params, "task.params",
                                                              f"task '{self.name}'"))
        self._added_terms(task)
        return self

    def _added_terms(self, task) -> None:
        """``terms``: each a term set's (luxogp.tasks.TermSet), added to a task that hosts them; ``term_params``
        checked against the models of the sets they come from."""
        sets = []
        for name in self.terms:
            if name not in registry.terms:
                can = [e.name for e in registry.terms.entries()]
                raise ValueError(f"task.terms: {name!r} is not a term that can be added to a task (those are: "
                                 f"{', '.join(can) or 'none'}){registry.did_you_mean(name, can)}")
            try:
                added = registry.terms.get(name)
            except registry.RegistryError as exc:
                raise ValueError(f"task.terms: {exc.message}") from None
            if added not in sets:
                sets.append(added)
        if sets and not task.hosts_terms:
            raise ValueError(f"task.terms: task '{self.name}' cannot take added terms (it has no step code for "
                             f"their lines)")
        if len(set(self.terms)) != len(self.terms):
            raise ValueError(f"task.terms: a term is listed twice ({', '.join(self.terms)})")
        mine = [t for s in sets for t in s.columns]
        missing = [t for t in mine if t not in self.terms]
        if missing:  # a term set adds all its columns: say so rather than add one not asked for
            raise ValueError(f"task.terms: {', '.join(missing)} come(s) with {', '.join(self.terms)}: list them too")
        given, completed = dict(self.term_params), {}
        for added in sets:
            if added.Params is None:
                continue
            own = {k: v for k, v in given.items() if k in added.Params.model_fields}
            completed |= checked_params(added.Params, own, "task.term_params", f"terms {', '.join(added.columns)}")
            given = {k: v for k, v in given.items() if k not in own}
        if given:
            known = [f for s in sets if s.Params is not None for f in s.Params.model_fields]
            key = next(iter(given))
            raise ValueError(f"task.term_params.{key}: unknown key (the added terms' parameters: "
                             f"{', '.join(known) or 'none'}){registry.did_you_mean(key, known)}")
        object.__setattr__(self, "term_params", completed)

    @property
    def case_time(self) -> float:
        """How long a fitness case is simulated: the allotment and the rest window (the shortest, with ``pace``)."""
        return self.duration + self.rest_time

    def allotment(self, distance: float) -> float:
        """The allotment of a case whose goal lies ``distance`` m from the start (s): the task's to say
        (:meth:`luxogp.tasks.Task.allotment`; hop's ``pace`` grows it with the goal)."""
        return registry.tasks.get(self.name).allotment(self, distance)

    def check_goal(self, distance: float, what: str = "") -> None:
        """Refuse a goal distance outside 0–MAX_GOAL m, or one whose allotment (``pace``) would be too long."""
        what = f"{what}: " if what else ""
        if not (math.isfinite(distance) and 0.0 <= distance <= MAX_GOAL):
            raise ValueError(f"{what}goal {shown(distance)} m is outside {span(0.0, MAX_GOAL, 'm')}")
        if self.allotment(distance) + self.rest_time > MAX_CASE_TIME:
            raise ValueError(f"{what}a goal {shown(distance)} m away at task.params.pace "
                             f"{shown(self.params.get('pace'))} m/s is "
                             f"allotted {shown(self.allotment(distance))} s; a case may last at most "
                             f"{shown(MAX_CASE_TIME)} s (with task.rest_time)")


class SimConfig(Section):
    backend: Annotated[str, registered(registry.backends)] = "pybullet"
    # the backend's own parameters, checked against its model (``Params``; the built-ins take none)
    backend_params: dict[str, Any] = Field(default_factory=dict)
    dt: Quantity(0.0001, 0.05, "s") = 1 / 240  # at most 0.05 s for a stable simulation
    gravity: Quantity(0.0, 100.0, "m/s²") = 9.81
    solver_iterations: Count(1, 1000) = 5
    floor_friction: Quantity(0.0, 10.0) = 0.8
    self_collision: bool = False
    settle_time: Quantity(0.0, 10.0, "s") = 0.25  # s the character rests, holding its neutral pose, before t = 0
    # The actuator: the trees evaluated this many times a second, their desired angles held in between
    # (None: every physics step, as GP-97); and the time constant (s) of a first-order low-pass on the
    # desired angles on their way to the springs (0: none).  Either keeps a controller from buzzing.
    control_rate: Quantity(0.01, 10_000.0, "Hz") | None = None
    target_smoothing: Quantity(0.0, 10.0, "s") = 0.0

    _own_backend_params = own_params("backend_params", registry.backends, "backend", "sim.backend_params")

    @model_validator(mode="after")
    def _control_rate_sane(self) -> SimConfig:
        if self.control_rate is not None and self.control_rate * self.dt > 1.0 + 1e-9:
            raise ValueError(f"sim.control_rate ({self.control_rate:g} Hz) must not exceed the physics rate "
                             f"(1 / sim.dt = {1 / self.dt:g} Hz)")
        return self


class CasesConfig(Section):
    count: Count(1, 1000) = 6
    goal_range: tuple[Quantity(0.0, MAX_GOAL, "m"), Quantity(0.0, MAX_GOAL, "m")] = (0.05, 0.60)
    min_spacing: Quantity(0.0, MAX_GOAL, "m") | None = None
    # poisson: Poisson-disk over the range; stratified: one goal drawn in each of count equal bins
    sampling: Annotated[str, registered(registry.samplers)] = "poisson"
    sampling_params: dict[str, Any] = Field(default_factory=dict)  # the sampler's own (its ``Params``)
    # down-sampling: each generation is judged on this many of the count goals (none: on all of them),
    # a seeded subset drawn anew every resample_every generations, spread over the pool's strata
    subset: Count(1, 1000) | None = None
    resample_every: Count(1, 100_000) = 1
    # validation goals (stratified, a stream of their own): the best of run is chosen on them, never on
    # the training cases; 0 keeps the best at phi = 1 on the training cases
    validation: Count(0, 1000) = 0
    validate_top: Count(1, 1000) = 5  # best of each generation scored on them

    _own_sampling_params = own_params("sampling_params", registry.samplers, "sampling", "cases.sampling_params")

    @model_validator(mode="after")
    def _range_ordered(self) -> CasesConfig:
        low, high = self.goal_range
        if high < low:
            raise ValueError(f"goal_range must be [low, high] with low <= high, got [{low}, {high}]")
        if self.subset is not None and self.subset > self.count:
            raise ValueError(f"subset ({self.subset}) must not exceed count ({self.count})")
        return self


class GPConfig(Section):
    population: Count(2, 1_000_000) = 400
    generations: Count(1, 100_000) = 50
    # lexicase: semi-dynamic epsilon-lexicase over the per-case errors (luxogp.search.selection)
    selection: Annotated[str, registered(registry.selections)] = "tournament"
    # the selection method's own parameters, checked against its model (``Params``): a plugin's reads
    # them as ``run.cfg.selection_params`` (tournament's size stays gp.tournament_size)
    selection_params: dict[str, Any] = Field(default_factory=dict)
    tournament_size: Count(1, 1000) = 6
    crossover_rate: Probability = 0.9
    mutation_rate: Probability = 0.0
    # Gaussian constant mutation: the share of offspring whose constants (those of one tree that has any)
    # each move by N(0, constant_sigma * max(1, |c|)), so a structure can refine its constants as it spreads
    constant_mutation_rate: Probability = 0.0
    constant_sigma: Quantity(1e-6, 100.0) = 0.1
    elitism: Count(0, 1_000_000) = 0
    init_depth: tuple[Count(1, 17), Count(1, 17)] = (2, 6)
    max_depth: Count(1, 60) = 17
    constant_range: tuple[Quantity(-1e4, 1e4), Quantity(-1e4, 1e4)] = (-30.0, 30.0)
    # the function set (the functions registry: luxogp's + - * % ifltz sin, and a plugin's): GP-97's
    # Table 1 by default; "sin" (of radians) adds a rhythm a tree can scale and shift, sin(k * t) a clock
    # of any frequency
    functions: list[Annotated[str, registered(registry.functions)]] = Field(
        default_factory=lambda: ["+", "-", "*", "%", "ifltz"], min_length=1)
    # sensors the trees may not read, e.g. [t]: without the clock a controller is a feedback law on the
    # figure's state and the goal (checked against the task's terminals when the run starts)
    exclude_terminals: list[str] = Field(default_factory=list)
    # skills carried over: controller files (relative to the config file) whose trees seed the first
    # generation, matched to this character's joints by name (luxogp.gp.transfer); start_share of the
    # population are copies of them in turn, each keeping its own random tree for a joint they lack
    start_from: list[str] = Field(default_factory=list)
    start_share: Probability = 0.1
    # a budget: the run ends after the generation in which this many fitness cases have been simulated
    # (validation included); generations is then the most it may take
    max_simulations: Count(1, 10**12) | None = None
    # after the last generation, tune the constants of this many of the best controllers with sep-CMA-ES
    # (luxogp.search.tune) on every training goal, spending at most tune_simulations cases (within max_simulations)
    tune_top: Count(0, 100) = 0
    tune_simulations: Count(1, 10**12) = 3000
    tune_sigma: Quantity(1e-6, 100.0) = 0.1  # first step, as a fraction of each constant's size (at least 1)
    # the step at the X (fitness.miss_weight) that tuning and the final choice among the tuned use
    # instead of the run's own: the search keeps the run's fitness, the last word counts the goals
    # that end on the X (null: the run's fitness.miss_weight)
    tune_miss_weight: Weight | None = None
    # islands: the population split into this many demes that breed apart; every migration_interval
    # generations each sends copies of its migrants best to the next one in a ring, replacing its worst
    islands: Count(1, 1000) = 1
    migration_interval: Count(1, 100_000) = 5
    migrants: Count(0, 1_000_000) = 2
    # a race between the islands: after this generation only the island whose best does best on the
    # validation goals (else on the training goals) goes on; the others end there
    cull_after: Count(0, 100_000) | None = None
    # what decides the race: "champion", each island's best of the cull generation (on its training
    # goals) scored on the validation goals then; "best_so_far", each island's best on the validation
    # goals over the whole race, its validate_top best validated every generation until the cull
    cull_by: Literal["champion", "best_so_far"] = "champion"
    # an age-layered population (ALPS, Hornby 2006): this many layers of equal size, each breeding from
    # itself and the layer below; an individual's age is the generations since its oldest ancestor was
    # made at random, layer i holds ages up to age_gap * (1, 2, 4, 9, 16, ...)[i] (the top one any age),
    # the too old move up if better than the worst there, and every age_gap generations the bottom
    # layer starts again from random individuals
    layers: Count(1, 100) = 1
    age_gap: Count(1, 100_000) = 5

    _own_selection_params = own_params("selection_params", registry.selections, "selection", "gp.selection_params")

    @model_validator(mode="after")
    def _consistent(self) -> GPConfig:
        if len(set(self.functions)) < len(self.functions):
            raise ValueError(f"functions lists a function twice: {' '.join(self.functions)}")
        lo, hi = self.init_depth
        if hi < lo:
            raise ValueError("init_depth must be [min, max] with min <= max")
        if hi > self.max_depth:
            raise ValueError("init_depth max must not exceed max_depth")
        deme = self.population // self.islands
        if deme < 2:
            raise ValueError(f"population {self.population} is too small for {self.islands} islands "
                             "(each needs at least 2 individuals)")
        if self.elitism >= deme:
            raise ValueError("elitism must be smaller than the population"
                             + (" of an island" if self.islands > 1 else ""))
        if self.islands > 1 and self.migrants >= deme:
            raise ValueError(f"migrants must be smaller than an island's population ({deme})")
        if self.cull_after is not None and self.islands < 2:
            raise ValueError("cull_after needs islands (gp.islands of 2 or more) to choose between")
        if self.cull_after is not None and self.cull_after >= self.generations - 1:
            raise ValueError(f"cull_after ({self.cull_after}) must come before the last generation "
                             f"({self.generations - 1})")
        if self.cull_by != "champion" and self.cull_after is None:
            raise ValueError(f"cull_by: '{self.cull_by}' decides a race: it needs cull_after")
        if self.constant_range[1] < self.constant_range[0]:
            raise ValueError("constant_range must be [low, high] with low <= high")
        if self.layers > 1 and (self.islands > 1 or self.cull_after is not None):
            raise ValueError("layers (an age-layered population) and islands are two ways of splitting the "
                             "population: use one")
        if self.layers > 1 and self.population // self.layers < 2:
            raise ValueError(f"population {self.population} is too small for {self.layers} layers "
                             "(each needs at least 2 individuals)")
        if self.layers > 1 and self.elitism >= self.population // self.layers:
            raise ValueError("elitism must be smaller than a layer's population")
        if len(self.start_from) > self.population:
            raise ValueError(f"start_from lists {len(self.start_from)} controllers for a population of "
                             f"{self.population}")
        if self.tune_top and self.max_simulations is not None and self.tune_simulations >= self.max_simulations:
            raise ValueError("tune_simulations must be smaller than max_simulations, which includes it")
        if self.tune_miss_weight is not None and not self.tune_top:
            raise ValueError("tune_miss_weight is the step tuning uses: it needs tune_top (1 or more)")
        return self


class FitnessConfig(Section):
    phase: Annotated[str, registered(registry.phases)] = "sqrt"
    phase_params: dict[str, Any] = Field(default_factory=dict)  # the phase function's own (its ``Params``)
    # the phase's clock: "generations" (GP-97: g / (G - 1)) or "simulations" (the share of gp.max_simulations
    # spent before the generation, tuning's share left out), so that phi reaches 1 when a budget ends the run
    phase_clock: Literal["generations", "simulations"] = "generations"
    distance_unit: Quantity(0.0001, MAX_GOAL, "m") = 0.1
    # style term -> weight; the terms are the task's (luxogp list terms), each left out at its default
    weights: dict[str, Weight] = Field(default_factory=dict)
    failure_penalty: Quantity(0.001, 1e6) = 100.0
    # a case that fell or is still moving faster than rest_speed (m/s) at its end scores its main goal
    # no better than not having moved: a lunge that lands near the X cannot outrank a hop that stands on it
    must_stand: bool = False
    rest_speed: Quantity(0.0001, 10.0, "m/s") = 0.05
    # a step at the X: a case whose main goal does not end within miss_radius m of the goal pays miss_weight
    # more (in distance units), so stopping on the X is worth more than stopping just short of it
    miss_weight: Weight = 0.0
    miss_radius: Quantity(0.0001, 1.0, "m") = 0.015

    _own_phase_params = own_params("phase_params", registry.phases, "phase", "fitness.phase_params")


class ParallelConfig(Section):
    # the evaluation engine (the engines registry): local (one process, or a pool of workers) or dask
    engine: Annotated[str, registered(registry.engines)] = "local"
    engine_params: dict[str, Any] = Field(default_factory=dict)  # the engine's own (its ``Params``)
    address: str | None = None  # a Dask scheduler, e.g. tcp://host:8786; none = start a local cluster
    batches_per_worker: Count(1, 1000) = 4
    # s of CPU per individual; one that uses more fails all its cases
    time_limit: Quantity(1e-6, 86_400.0, "s") | None = 60.0
    retries: Count(0, 100) = 2  # re-runs of an individual whose worker died

    _own_engine_params = own_params("engine_params", registry.engines, "engine", "parallel.engine_params")

    @model_validator(mode="after")
    def _address_needs_dask(self) -> ParallelConfig:
        if self.address and self.engine != "dask":
            raise ValueError("parallel.address needs parallel.engine: dask")
        return self


class OutputConfig(Section):
    dir: str = "runs"
    plots: bool = True
    report: bool = True  # report.html at the end of the run


class RunConfig(Section):
    name: str = "run"
    seed: Count(0, 2**32 - 1) = 1
    workers: Count(1, 1024) | None = None
    character: str = "lamp"
    # default factories, not instances: a TaskConfig checks its params against the task's class, which
    # must not be imported while this module is (the task modules import the fitness layer, which imports this)
    task: TaskConfig = Field(default_factory=TaskConfig)
    sim: SimConfig = Field(default_factory=SimConfig)
    cases: CasesConfig = Field(default_factory=CasesConfig)
    gp: GPConfig = Field(default_factory=GPConfig)
    fitness: FitnessConfig = Field(default_factory=FitnessConfig)
    parallel: ParallelConfig = Field(default_factory=ParallelConfig)
    output: OutputConfig = Field(default_factory=OutputConfig)
    export: ExportConfig = Field(default_factory=ExportConfig)
    interactive: InteractiveConfig = Field(default_factory=InteractiveConfig)
    _base_dir: Path | None = PrivateAttr(default=None)  # the folder of the file it was loaded from

    @property
    def base_dir(self) -> Path | None:
        """The folder of the YAML file this config was loaded from: relative paths in it are read from there."""
        return self._base_dir

    def __eq__(self, other: object) -> bool:  # where a config was read from is not part of it
        return isinstance(other, RunConfig) and self.__dict__ == other.__dict__

    __hash__ = None  # type: ignore[assignment]  # mutable model, as pydantic's

    @model_validator(mode="after")
    def _task_terms(self) -> RunConfig:
        """Check the style weights against the task's terms and fill in the defaults, in the task's order."""
        layout = registry.tasks.get(self.task.name).layout_for(self.task)
        for term in self.fitness.weights:
            if term not in layout.terms:
                raise ValueError(f"fitness.weights.{term}: task '{self.task.name}' has no style term '{term}' "
                                 f"(its terms: {', '.join(layout.terms)}){registry.did_you_mean(term, layout.terms)}")
        if self.gp.cull_by == "best_so_far" and not self.cases.validation:
            raise ValueError("gp.cull_by: 'best_so_far' judges the islands on validation goals: it needs "
                             "cases.validation")
        try:
            self.task.check_goal(self.cases.goal_range[1], "cases.goal_range")
        except ValueError as exc:
            raise ValueError(str(exc)) from None
        if self.fitness.phase_clock == "simulations" and self.gp.max_simulations is None:
            raise ValueError("fitness.phase_clock: 'simulations' needs gp.max_simulations (a budget to measure by)")
        full = {t: float(self.fitness.weights.get(t, default)) for t, default in layout.terms.items()}
        object.__setattr__(self.fitness, "weights", full)
        return self

    def to_dict(self) -> dict[str, Any]:
        """Plain data, as written to the run folder's ``config.yaml``."""
        return _plain(self.model_dump(mode="python"))


def _plain(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


# --------------------------------------------------------------------------- loading


def load_config(
    path: str | Path | None = None,
    overrides: list[str] | dict[str, Any] | None = None,
    data: dict[str, Any] | None = None,
) -> RunConfig:
    """Load, override and validate a run configuration.

    ``path`` is a YAML file; ``data`` a mapping used instead of (or on top of)
    it; ``overrides`` either ``["gp.population=50", ...]`` or a dict of dotted
    key paths.
    """
    source = str(path) if path is not None else "<config>"
    raw: dict[str, Any] = {}
    if path is not None:
        raw = read_yaml(path)
    if data:
        raw = _merge(raw, data)
    for key, value in parse_overrides(overrides, source):
        _set_path(raw, moved_key(key), value, source)
    config = validate(raw, source)
    if path is not None:
        config._base_dir = Path(path).parent
    return config


#: the largest config or sweep file read (the shipped ones are a few kB)
MAX_CONFIG_BYTES = 1_000_000


def read_yaml(path: str | Path) -> dict[str, Any]:
    """A YAML mapping from a regular file of at most 1 MB, its aliases expanded within a limit."""
    path = Path(path)
    text = read_user_text(path, MAX_CONFIG_BYTES, ConfigError)
    try:
        raw = load_yaml(text)
    except AliasBomb as exc:
        raise ConfigError(f"invalid YAML ({exc})", path) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"{where}invalid YAML ({problem})", path) from None
    except RecursionError:
        raise ConfigError("invalid YAML (nested too deeply)", path) from None
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise ConfigError(f"expected a mapping of settings, got {type(raw).__name__}", path)
    return raw


def validate(raw: dict[str, Any], source: str = "<config>") -> RunConfig:
    try:
        return RunConfig.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(describe(exc, raw, RunConfig), source) from None


def moved_key(key: str) -> str:
    """An override's key path, ``task.pace`` (and the others of :data:`MOVED_TO_PARAMS`) read as the
    ``task.params.pace`` it became, so that ``--set task.pace=...`` overrides the config's value."""
    section, _, rest = key.partition(".")
    head = rest.split(".", 1)[0]
    return f"task.params.{rest}" if section == "task" and head in MOVED_TO_PARAMS else key


def parse_overrides(overrides: list[str] | dict[str, Any] | None, source: str):
    if not overrides:
        return []
    if isinstance(overrides, dict):
        return list(overrides.items())
    pairs = []
    for item in overrides:
        key, sep, text = item.partition("=")
        if not sep or not key.strip():
            raise ConfigError(f"--set expects key.path=value, got {item!r}", source)
        try:
            value = load_yaml(text) if text.strip() else None
        except AliasBomb as exc:
            raise ConfigError(f"--set {key.strip()}: {exc}", source) from None
        except yaml.YAMLError:
            value = text
        pairs.append((key.strip(), value))
    return pairs


def _set_path(raw: dict[str, Any], key: str, value: Any, source: str) -> None:
    parts = key.split(".")
    node = raw
    for i, part in enumerate(parts[:-1]):
        child = node.get(part)
        if child is None:
            child = node[part] = {}
        if not isinstance(child, dict):
            raise ConfigError(f"--set {key}: '{'.'.join(parts[: i + 1])}' is not a section", source)
        node = child
    node[parts[-1]] = value


def _merge(base: dict[str, Any], extra: dict[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for key, value in extra.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = _merge(out[key], value)
        else:
            out[key] = value
    return out


def dump_config(config: RunConfig) -> str:
    return yaml.safe_dump(config.to_dict(), sort_keys=False)
