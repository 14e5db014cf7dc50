"""luxogp's own plugins, as data: (kind, name, target, description).

Targets are ``"module:attr"`` strings, so that registering imports nothing: a
backend's engine, an exporter's pxr or a task's numpy code is loaded only when a
run uses it, and :mod:`luxogp.registry` stays the bottom layer.  The style terms
listed here are those any task can take (a :class:`luxogp.tasks.TermSet`); each
task declares its own besides (``Task.layout.terms``), and ``luxogp list terms``
reads those from the tasks.
"""

from __future__ import annotations

BUILTINS: tuple[tuple[str, str, str, str], ...] = (
    ("tasks", "hop", "luxogp.tasks.hop:HopTask", "GP-97's hop: bring the base to rest on an X at a goal distance"),
    ("tasks", "goal_in_plane", "luxogp.tasks.plane:GoalInPlaneTask",
     "hop to an X at a distance and a bearing: cases over an annulus sector"),
    ("tasks", "keyframes", "luxogp.tasks.keys:KeyframesTask",
     "hop to the X through an animator's key poses (joint angles, base height or position at key times)"),
    ("tasks", "limbo", "luxogp.tasks.limbo:LimboTask",
     "GP-97's limbo: hop to the X under a pole across the path without touching it"),
    ("tasks", "hop_flight", "luxogp.tasks.flight:FlightHopTask",
     "hop, in hops: style terms that ask for flight (shuffle) and punish chatter"),
    ("terms", "chatter", "luxogp.tasks.flight:FlightTerms",
     "take-offs a second before arrival over max_take_offs (1 at that rate or more); any task (task.terms)"),
    ("terms", "shuffle", "luxogp.tasks.flight:FlightTerms",
     "1 - the share of the travel before arrival made in flights of min_flight or more; any task (task.terms)"),
    ("terms", "apex", "luxogp.tasks.motion:MotionFigures",
     "a figure, not a style term: the base's greatest height above its start (m); any task (task.terms)"),
    ("terms", "landings", "luxogp.tasks.motion:MotionFigures",
     "a figure, not a style term: flights of min_hop s or more, landed; any task (task.terms)"),
    ("terms", "airtime", "luxogp.tasks.motion:MotionFigures",
     "a figure, not a style term: the time in those flights (s); any task (task.terms)"),
    ("functions", "+", "luxogp.gp.primitives:ADD", "a + b"),
    ("functions", "-", "luxogp.gp.primitives:SUB", "a - b"),
    ("functions", "*", "luxogp.gp.primitives:MUL", "a * b"),
    ("functions", "%", "luxogp.gp.primitives:DIV", "protected division: a / b, or 1 where b is 0 (Koza's)"),
    ("functions", "ifltz", "luxogp.gp.primitives:IFLTZ", "b if a < 0 else c"),
    ("functions", "sin", "luxogp.gp.primitives:SIN", "sin of radians, the same bits on every CPU"),
    ("engines", "local", "luxogp.search.parallel:local_engine",
     "this machine: in the process for one worker, else a process pool that survives its workers"),
    ("engines", "dask", "luxogp.search.parallel:dask_engine",
     "a Dask cluster: parallel.address's scheduler, or a local cluster of worker processes"),
    ("selections", "tournament", "luxogp.search.selection:tournament",
     "the best of gp.tournament_size individuals drawn at random"),
    ("selections", "proportionate", "luxogp.search.selection:proportionate",
     "roulette on Koza's adjusted fitness 1 / (1 + f)"),
    ("selections", "lexicase", "luxogp.search.selection:lexicase",
     "semi-dynamic epsilon-lexicase over per-goal fitness and the task's lexicase terms"),
    ("phases", "sqrt", "luxogp.tasks.fitness:phase_sqrt",
     "phi = sqrt(x), x = g / (G - 1) or the budget spent: GP-97's"),
    ("phases", "linear", "luxogp.tasks.fitness:phase_linear", "phi = x, the run's progress"),
    ("phases", "constant", "luxogp.tasks.fitness:phase_constant", "phi = 1 from the first generation"),
    ("samplers", "poisson", "luxogp.tasks.cases:poisson_goals",
     "Poisson-disk goals over the range (GP-97's spread of fitness cases)"),
    ("samplers", "stratified", "luxogp.tasks.cases:stratified_goals",
     "one goal drawn in each of count equal bins, so both ends are always trained"),
    ("backends", "pybullet", "luxogp.sim.pybullet_backend:PyBulletWorld",
     "Bullet through pybullet, one direct client per process"),
    ("backends", "mujoco", "luxogp.sim.mujoco_backend:MuJoCoWorld",
     "MuJoCo, the URDF through its own compiler"),
    ("exporters", "usda", "luxogp.export.formats:USDA", "USD, text"),
    ("exporters", "usdc", "luxogp.export.formats:USDC", "USD, binary crate"),
    ("exporters", "usdz", "luxogp.export.formats:USDZ", "USD, zip package"),
    ("exporters", "glb", "luxogp.export.formats:GLB", "glTF 2.0, binary"),
    ("exporters", "gltf", "luxogp.export.formats:GLTF", "glTF 2.0, JSON with the buffer embedded"),
    ("exporters", "bvh", "luxogp.export.formats:BVH", "BVH motion capture: the links as a skeleton, Y-up"),
    ("exporters", "gif", "luxogp.export.formats:GIF", "preview animation rendered on the CPU"),
    ("exporters", "png", "luxogp.export.formats:PNG", "filmstrip of overlaid poses"),
)
