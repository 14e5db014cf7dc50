"""luxogp's own plugins, registered by name (:mod:`luxogp.registry`).

Targets are ``"module:attr"`` strings, so that registering loads nothing: a
backend's engine, an exporter's pxr or a task's numpy code is imported only
when a run uses it.
"""

from __future__ import annotations

from luxogp import registry as r


def register() -> None:
    r.tasks.register("hop", "luxogp.tasks.hop:HopTask",
                     "GP-97's hop: bring the base to rest on an X at a goal distance")

    from luxogp.tasks import hop  # its style terms are declared with it

    for name in hop.LAYOUT.terms:
        r.terms.register(name, "luxogp.tasks.hop:HopTask", f"{hop.TERMS_HELP[name]} (hop)")

    r.selections.register("tournament", "luxogp.selection:tournament",
                          "the best of gp.tournament_size individuals drawn at random")
    r.selections.register("proportionate", "luxogp.selection:proportionate",
                          "roulette on Koza's adjusted fitness 1 / (1 + f)")
    r.selections.register("lexicase", "luxogp.selection:lexicase",
                          "semi-dynamic epsilon-lexicase over per-goal fitness, falls and motion after the goal")

    r.phases.register("sqrt", "luxogp.fitness:phase_sqrt", "phi = sqrt(g / (G - 1)), GP-97's phase-in of style")
    r.phases.register("linear", "luxogp.fitness:phase_linear", "phi = g / (G - 1)")
    r.phases.register("constant", "luxogp.fitness:phase_constant", "phi = 1 from the first generation")

    r.samplers.register("poisson", "luxogp.tasks.cases:poisson_goals",
                        "Poisson-disk goals over the range (GP-97's spread of fitness cases)")
    r.samplers.register("stratified", "luxogp.tasks.cases:stratified_goals",
                        "one goal drawn in each of count equal bins, so both ends are always trained")

    r.backends.register("pybullet", "luxogp.sim.pybullet_backend:PyBulletWorld",
                        "Bullet through pybullet, one direct client per process")

    for fmt in ("usda", "usdc", "usdz", "glb", "gltf", "gif", "png"):
        r.exporters.register(fmt, f"luxogp.export.formats:{fmt.upper()}", _EXPORT_TEXT[fmt])


_EXPORT_TEXT = {"usda": "USD, text", "usdc": "USD, binary crate", "usdz": "USD, zip package",
                "glb": "glTF 2.0, binary", "gltf": "glTF 2.0, JSON with the buffer embedded",
                "gif": "preview animation rendered on the CPU", "png": "filmstrip of overlaid poses"}
