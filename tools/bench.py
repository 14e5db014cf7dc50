"""luxogp's speed, measured side by side in one run (ratios are what count).

    python tools/bench.py [--quick] [--json FILE]

Figures, on the lamp with a 3 s allotment at 240 Hz:
  * physics floor: a constant controller with the minimum engine calls per step
    (joint states, torques, step);
  * luxogp's evaluation path on a seeded ramped half-and-half population and on
    trees from an evolved run, and the ratio to the floor;
  * the plain-Python path (a task's per-step observe and a backend's read/step called
    through luxogp.sim.program's adapters, as a third-party plugin runs) on the same
    evolved trees, and its ratio to the fast path;
  * a straightforward reference (DEAP gp.compile per tree, per-joint pybullet
    queries and motor calls every step, one process) and the speed-up over it;
  * simulations per second with 1 and 2 worker processes, and the scaling;
  * peak memory per worker;
  * the wall time of configs/lamp_hop_quick_scratch.yaml (the former demo, from random trees on pybullet:
    the trees benchmarked above are its last generation), and projected wall times of the
    Table-1 and tuned configs from the measured rates;
  * the same trees on the MuJoCo backend (sim.backend: mujoco): its own
    floor (qpos/qvel reads, torques into qfrc_applied, mj_step), its evaluation path and
    the ratio to that floor, its cost per simulation against pybullet's on the same
    trees, its throughput and projected Table-1 wall time;
  * the recipe (configs/lamp_hop.yaml) on each backend: the same trees on its own cases
    (allotments growing with the goal, a rest window), the cost per case and its wall time
    projected from its cap of simulated cases, which most of its runs reach;
  * a whole short run of configs/lamp_hop_quick.yaml on 2 workers on each backend: its cost per
    case against the evaluation path's on its own final population, and the parent's share of
    its wall time broken down (breeding, keys and cache, fitness, pickling, checkpoints, hooks).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import random
import sys
import time
from pathlib import Path

import numpy as np
import pybullet as pb
from deap import gp

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import luxogp  # noqa: E402
from luxogp.character import resolve_character  # noqa: E402
from luxogp.config import load_config  # noqa: E402
from luxogp.gp.controller import controller_code  # noqa: E402
from luxogp.gp.primitives import make_pset  # noqa: E402
from luxogp.gp.rng import stream  # noqa: E402
from luxogp.gp.tree import Const, Op, Var, from_deap  # noqa: E402
from luxogp.search.evolve import Generation, Individual  # noqa: E402
from luxogp.search.parallel import CaseRunner, EvalSpec, PoolEvaluator  # noqa: E402
from luxogp.sim import simulate  # noqa: E402
from luxogp.sim.program import build_program  # noqa: E402

GOALS = (0.12, 0.33, 0.51)


def spec_for(config) -> EvalSpec:
    return EvalSpec(str(resolve_character(config.character)), config.sim, config.task, config.fitness, GOALS)


def ramped_population(terminals, n: int, seed: int):
    pset = make_pset(terminals)
    with stream(random.Random(seed)):
        return [tuple(tuple(from_deap(gp.PrimitiveTree(gp.genHalfAndHalf(pset, 2, 6)))) for _ in range(3))
                for _ in range(n)]


def per_sim(fn, sims: int, repeat: int = 3) -> float:
    """Best of ``repeat`` timings of ``fn()`` (which runs ``sims`` simulations), in ms per simulation."""
    best = math.inf
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return 1000 * best / sims


# --------------------------------------------------------------------------- floor and reference


def floor_run(runner: CaseRunner, sims: int) -> None:
    """Constant (neutral) controller, minimum engine calls: joint states, torques, step."""
    w = runner.world
    ch = w.character
    cid, body, ids = w.cid, w.body, w.joint_ids
    kp, kd, lim, neutral = (list(map(float, a)) for a in (ch.kp, ch.kd, ch.torque_limit, ch.neutral))
    steps = round(runner.spec.task.duration / w.dt)
    client = {} if cid == 0 else {"physicsClientId": cid}  # the fastest call forms, as luxogp's own loop
    for _ in range(sims):
        w.reset()
        for _ in range(steps):
            js = pb.getJointStates(body, ids, cid)
            tau = [min(max(kp[i] * (neutral[i] - js[i][0]) - kd[i] * js[i][1], -lim[i]), lim[i]) for i in range(3)]
            pb.setJointMotorControlArray(body, ids, pb.TORQUE_CONTROL, forces=tau, **client)
            pb.stepSimulation(cid)


def mujoco_floor_run(runner: CaseRunner, sims: int) -> None:
    """MuJoCo's floor: a constant (neutral) controller, joint reads, torques into qfrc_applied, mj_step."""
    import mujoco

    w = runner.world
    ch = w.character
    m, d = w.model, w.data
    qadr, dadr = w._qadr, w._dadr
    kp, kd, lim, neutral = (list(map(float, a)) for a in (ch.kp, ch.kd, ch.torque_limit, ch.neutral))
    steps = round(runner.spec.task.duration / w.dt)
    qpos, qvel, qfrc, step = d.qpos, d.qvel, d.qfrc_applied, mujoco.mj_step
    for _ in range(sims):
        w.reset()
        for _ in range(steps):
            q, dq = qpos.tolist(), qvel.tolist()
            for i in range(3):
                qfrc[dadr[i]] = min(max(kp[i] * (neutral[i] - q[qadr[i]]) - kd[i] * dq[dadr[i]], -lim[i]), lim[i])
            step(m, d)


def plain_run(runner: CaseRunner, trees) -> None:
    """As ``runner.run``, with the task and the backend through the plain-Python adapters."""
    program = build_program(runner.world, controller_code(trees, runner.task.terminals), runner.task, plain=True)
    for goal in runner.spec.goals:
        simulate(runner.world, program, runner.task.episode(goal), runner.spec.task.case_time)


REF_NAMES = {"+": "add", "-": "sub", "*": "mul", "%": "pdiv", "ifltz": "ifltz"}


def reference_pset(terminals):
    from luxogp.gp.primitives import IMPLEMENTATIONS

    pset = gp.PrimitiveSet("reference", len(terminals))
    pset.renameArguments(**{f"ARG{i}": t for i, t in enumerate(terminals)})
    for name, ref in REF_NAMES.items():
        pset.addPrimitive(IMPLEMENTATIONS[name], 3 if name == "ifltz" else 2, name=ref)
    return pset


def python_expr(tokens) -> str:
    pos = 0

    def build():
        nonlocal pos
        tok = tokens[pos]
        pos += 1
        if isinstance(tok, Op):
            return f"{REF_NAMES[tok.name]}({', '.join(build() for _ in range(tok.arity))})"
        return tok.name if isinstance(tok, Var) else repr(float(tok.value))

    return build()


def reference_run(runner: CaseRunner, population, pset) -> None:
    """The straightforward way: gp.compile per tree, per-joint queries and motor calls."""
    w = runner.world
    ch = w.character
    cid, body, floor = w.cid, w.body, w.floor
    steps = round(runner.spec.task.duration / w.dt)
    weight = ch.total_mass * 9.81
    for trees in population:
        funcs = [gp.compile(python_expr(t), pset) for t in trees]  # generated by us, not user text
        for goal in GOALS:
            w.reset()
            met = 0.0
            for k in range(steps):
                q = [pb.getJointState(body, j, physicsClientId=cid)[0] for j in w.joint_ids]
                dq = [pb.getJointState(body, j, physicsClientId=cid)[1] for j in w.joint_ids]
                (x, y, z), _ = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
                (vx, vy, vz), _ = pb.getBaseVelocity(body, physicsClientId=cid)
                force = sum(c[9] for c in pb.getContactPoints(body, floor, physicsClientId=cid) if c[3] == -1)
                dist = math.hypot(x - goal, y)
                met = 1.0 if dist < 0.015 else met
                sensors = (k * w.dt, *[math.degrees(a - n) for a, n in zip(q, ch.neutral)], force / weight,
                           100 * (x - goal), 100 * y, 100 * z, 100 * vx, 100 * vy, 100 * vz, met, 100 * dist)
                for i, j in enumerate(w.joint_ids):
                    desired = float(np.clip(ch.neutral[i] + math.radians(funcs[i](*sensors)), ch.lower[i], ch.upper[i]))
                    tau = float(np.clip(ch.kp[i] * (desired - q[i]) - ch.kd[i] * dq[i], -ch.torque_limit[i],
                                        ch.torque_limit[i]))
                    pb.setJointMotorControl2(body, j, pb.TORQUE_CONTROL, force=tau, physicsClientId=cid)
                pb.stepSimulation(physicsClientId=cid)


# --------------------------------------------------------------------------- throughput


def throughput(spec: EvalSpec, population, workers: int) -> tuple[float, list[float]]:
    """Simulations per second through the local process pool, and each worker's peak RSS (MiB)."""
    pool = PoolEvaluator(spec, workers)
    try:
        pool.evaluate(population[: 2 * workers])  # warm up: worlds loaded
        start = time.perf_counter()
        pool.evaluate(population)
        rate = len(population) * len(spec.goals) / (time.perf_counter() - start)
        peaks = [peak_rss(pid) for pid in pool.pool.pids()]
    finally:
        pool.close()
    return rate, peaks


def peak_rss(pid: int) -> float:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return float("nan")


def evolved_population(config_path: Path, quick: bool) -> tuple[list, float, float]:
    """Trees from the last generation of an evolved run, the run's wall time and its mean reuse."""
    overrides = {"output.plots": False, "export.enabled": False}
    if quick:
        overrides |= {"gp.population": 40, "gp.generations": 4}
    config = load_config(config_path, overrides=overrides)
    last: list[Individual] = []
    reuse: list[float] = []

    def keep(gen: Generation, population: list[Individual]) -> None:
        last[:] = population
        reuse.append(gen.reused)

    start = time.perf_counter()
    luxogp.run(config, write=False, hooks=[keep])
    wall = time.perf_counter() - start
    return [ind.tokens() for ind in last], wall, float(np.mean(reuse[1:])) if len(reuse) > 1 else 0.0


def mujoco_figures(config, ramped, evolved, fig: dict[str, float], n_pop: int, repeat: int,
                   reuse: float) -> list[tuple[str, str, str]]:
    """The MuJoCo backend on the same trees."""
    mj_config = config.model_copy(update={"sim": config.sim.model_copy(update={"backend": "mujoco"})})
    spec = spec_for(mj_config)
    runner = CaseRunner(spec)
    sims = len(GOALS)
    zero = (((Const(0.0),),) * 3)
    fig["mujoco_floor_ms"] = per_sim(lambda: mujoco_floor_run(runner, 3 * sims), 3 * sims, repeat)
    fig["mujoco_constant_ms"] = per_sim(lambda: [runner.run(zero) for _ in range(3)], 3 * sims, repeat)
    fig["mujoco_ramped_ms"] = per_sim(lambda: [runner.run(t) for t in ramped], n_pop * sims, repeat)
    fig["mujoco_evolved_ms"] = per_sim(lambda: [runner.run(t) for t in evolved], len(evolved) * sims, repeat)
    runner.close()
    rate2, _ = throughput(spec, ramped + evolved, 2)
    fig["mujoco_sims_per_s_2"] = rate2
    c = load_config(ROOT / "configs/lamp_hop_table1.yaml")
    needed = c.gp.population * c.gp.generations * c.cases.count * (1 - reuse) * (c.task.duration / config.task.duration)
    fig["mujoco_table1_projected_min"] = needed / rate2 / 60
    floor = fig["mujoco_floor_ms"]
    return [
        ("MuJoCo floor (constant controller, minimum calls)", f"{floor:7.2f} ms/sim",
         f"{floor / fig['floor_ms']:.2f} x pybullet floor"),
        ("MuJoCo, luxogp path, constant controller", f"{fig['mujoco_constant_ms']:7.2f} ms/sim",
         f"{fig['mujoco_constant_ms'] / floor:.2f} x MuJoCo floor"),
        (f"MuJoCo, luxogp path, ramped population ({n_pop})", f"{fig['mujoco_ramped_ms']:7.2f} ms/sim",
         f"{fig['mujoco_ramped_ms'] / floor:.2f} x MuJoCo floor"),
        (f"MuJoCo, luxogp path, evolved trees ({len(evolved)})", f"{fig['mujoco_evolved_ms']:7.2f} ms/sim",
         f"{fig['mujoco_evolved_ms'] / floor:.2f} x MuJoCo floor"),
        ("MuJoCo against pybullet, the same evolved trees", "",
         f"{fig['mujoco_evolved_ms'] / fig['luxogp_evolved_ms']:.2f} x pybullet's cost"),
        ("MuJoCo throughput, 2 worker processes", f"{rate2:7.1f} sims/s",
         f"{rate2 / fig['sims_per_s_2']:.2f} x pybullet's"),
        ("configs/lamp_hop_table1.yaml on MuJoCo, projected", f"{fig['mujoco_table1_projected_min']:7.1f} min",
         "2 workers"),
    ]


def recipe_figures(evolved, fig: dict[str, float], repeat: int) -> list[tuple[str, str, str]]:
    """The recipe's own cases on each installed backend: cost per case, and a run's projected wall time.

    A recipe run simulates at most its cap of cases (``gp.max_simulations``, validation and
    tuning included; most runs reach it), so its wall time is at most that cap at the cost of
    its cases: measured here on the bench goals, scaled to the mean simulated time of a case
    over the goal range, and spread over 2 workers at pybullet's measured scaling.
    """
    c = load_config(ROOT / "configs/lamp_hop.yaml")
    backends = ("pybullet", "mujoco")  # both dependencies of luxogp
    grid = np.linspace(*c.cases.goal_range, 56).tolist()
    rows = []
    for backend in backends:
        bc = c.model_copy(update={"sim": c.sim.model_copy(update={"backend": backend})})
        runner = CaseRunner(spec_for(bc))
        mean_case_s = float(np.mean([runner.task.episode(g).case_time for g in grid]))
        bench_s = sum(runner.task.episode(g).case_time for g in GOALS)
        ms = per_sim(lambda r=runner: [r.run(t) for t in evolved], len(evolved) * len(GOALS), repeat)
        runner.close()
        per_case = ms * len(GOALS) / bench_s * mean_case_s  # ms for a case of the mean length
        fig[f"recipe_{backend}_case_ms"] = per_case
        fig[f"recipe_{backend}_projected_min"] = c.gp.max_simulations * per_case / 1000 / fig["scaling_2"] / 60
        fig["recipe_mean_case_s"] = mean_case_s
    rows.append((f"recipe case ({fig['recipe_mean_case_s']:.2f} s simulated), pybullet",
                 f"{fig['recipe_pybullet_case_ms']:7.2f} ms/case", "1 process"))
    rows.append((f"recipe case ({fig['recipe_mean_case_s']:.2f} s simulated), MuJoCo",
                 f"{fig['recipe_mujoco_case_ms']:7.2f} ms/case",
                 f"{fig['recipe_mujoco_case_ms'] / fig['recipe_pybullet_case_ms']:.2f} x pybullet's"))
    for backend in backends:
        rows.append((f"configs/lamp_hop.yaml ({c.gp.max_simulations:,} cases) on {backend}, projected",
                     f"{fig[f'recipe_{backend}_projected_min']:7.1f} min", "2 workers"))
    return rows


#: the parent's own work in a run (luxogp.search.evolve.WALL, and the pool's pickling), as the run row names it
PARENT = (("breed", "breeding"), ("cache", "keys and cache"), ("fitness", "fitness"), ("send", "pickling out"),
          ("receive", "unpickling back"), ("checkpoint", "checkpoints"), ("hooks", "log and kept bests"))


def run_figures(fig: dict[str, float], quick: bool) -> list[tuple[str, str, str]]:
    """A whole short run of configs/lamp_hop_quick.yaml on 2 workers, on each backend, against the cost per case
    of the same evaluation path on the run's own final population (its trees and goals, the same 2 workers).

    What is left of the run's wall time beside waiting for the workers is the parent's share: breeding, the
    trees' keys and the cache, fitness, pickling the work out and the answers back, checkpoints, the hooks,
    and the rest (the pool's start, the first population, the best's bookkeeping).
    """
    import tempfile

    generations = 2 if quick else 4
    rows = []
    for backend in ("pybullet", "mujoco"):
        config = load_config(ROOT / "configs" / "lamp_hop_quick.yaml", overrides={
            "gp.generations": generations, "workers": 2, "sim.backend": backend, "export.enabled": False,
            "output.report": False, "output.plots": False})
        with tempfile.TemporaryDirectory() as folder:
            result = luxogp.run(config, out=Path(folder) / "run")
        wall, cases = result.extras["wall"], int(result.log["simulations"].sum())
        run_ms = 1000 * wall["total"] / cases
        trees = [ind.tokens() for ind in result.extras["population"]]
        spec = EvalSpec(str(resolve_character(config.character)), config.sim, config.task, config.fitness,
                        tuple(g.goal for g in result.goals))
        pool = PoolEvaluator(spec, 2)
        try:
            pool.evaluate(trees[:4])  # warm up: worlds loaded
            best = math.inf
            for _ in range(3):  # the best of three, as the other rows
                start = time.perf_counter()
                pool.evaluate(trees)
                best = min(best, time.perf_counter() - start)
            bench_ms = 1000 * best / (len(trees) * len(spec.goals))
        finally:
            pool.close()
        own = {name: wall.get(key, 0.0) for key, name in PARENT}
        inside = wall.get("send", 0.0) + wall.get("receive", 0.0)  # the pickling happens while it waits
        rest = wall["total"] - wall["evaluate"] - (sum(own.values()) - inside)
        fig[f"run_{backend}_case_ms"], fig[f"run_{backend}_bench_case_ms"] = run_ms, bench_ms
        fig[f"run_{backend}_parent_share"] = (wall["total"] - wall["evaluate"] + inside) / wall["total"]
        parts = ", ".join(f"{name} {100 * v / wall['total']:.1f} %" for name, v in own.items())
        rows.append((f"a run of lamp_hop_quick.yaml, {config.gp.population} x {generations}, on {backend}",
                     f"{run_ms:7.2f} ms/case", f"{run_ms / bench_ms:.2f} x the bench's cost per case on its "
                     f"trees ({bench_ms:.2f} ms), 2 workers"))
        rows.append(("  of its wall time, the parent's own work",
                     f"{100 * fig[f'run_{backend}_parent_share']:7.1f} %",
                     f"{parts}, the rest {100 * rest / wall['total']:.1f} % (the pool's start, the first population)"))
        waiting = (wall["evaluate"] - inside) / wall["total"]
        rows.append(("  of its wall time, waiting for the workers", f"{100 * waiting:7.1f} %",
                     "their cases, and the ends of generations where one worker has finished before the other"))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer simulations, a short stand-in evolved run")
    parser.add_argument("--json", type=Path, help="also write the figures as JSON")
    args = parser.parse_args()
    n_pop = 12 if args.quick else 40
    repeat = 2 if args.quick else 3

    config = load_config(ROOT / "configs" / "lamp_hop_table1.yaml", overrides={"task.duration": 3.0})
    spec = spec_for(config)
    runner = CaseRunner(spec)
    terminals = runner.task.terminals
    ramped = ramped_population(terminals, n_pop, seed=7)

    print(f"luxogp {luxogp.__version__} bench - {platform.processor() or platform.machine()}, "
          f"{os.cpu_count()} cores, Python {platform.python_version()}, pybullet {pb.getAPIVersion()}")
    print(f"lamp, {config.task.duration:g} s allotment at {1 / config.sim.dt:g} Hz, "
          f"{config.sim.solver_iterations} solver iterations, self-collision {config.sim.self_collision}")

    print("evolving the trees to benchmark on (configs/lamp_hop_quick_scratch.yaml)...", flush=True)
    evolved, quick_wall, reuse = evolved_population(ROOT / "configs" / "lamp_hop_quick_scratch.yaml", args.quick)
    evolved = evolved[:n_pop]
    zero = (((Const(0.0),),) * 3)

    sims = len(GOALS)
    fig: dict[str, float] = {}
    fig["floor_ms"] = per_sim(lambda: floor_run(runner, 3 * sims), 3 * sims, repeat)
    fig["luxogp_constant_ms"] = per_sim(lambda: [runner.run(zero) for _ in range(3)], 3 * sims, repeat)
    fig["luxogp_ramped_ms"] = per_sim(lambda: [runner.run(t) for t in ramped], n_pop * sims, repeat)
    fig["luxogp_evolved_ms"] = per_sim(lambda: [runner.run(t) for t in evolved], len(evolved) * sims, repeat)
    fig["plain_evolved_ms"] = per_sim(lambda: [plain_run(runner, t) for t in evolved], len(evolved) * sims, repeat)
    ref_pset = reference_pset(terminals)
    n_ref = max(3, n_pop // 4)
    fig["reference_ramped_ms"] = per_sim(lambda: reference_run(runner, ramped[:n_ref], ref_pset), n_ref * sims, 1)
    fig["luxogp_ramped_subset_ms"] = per_sim(lambda: [runner.run(t) for t in ramped[:n_ref]], n_ref * sims, repeat)
    runner.close()

    rate1, peaks1 = throughput(spec, ramped + evolved, 1)
    rate2, peaks2 = throughput(spec, ramped + evolved, 2)
    fig.update(sims_per_s_1=rate1, sims_per_s_2=rate2, scaling_2=rate2 / rate1,
               peak_rss_worker_mib=max(peaks1 + peaks2), quick_run_wall_s=quick_wall, reuse=reuse)

    def projected(path: str) -> float:
        """Seconds: the config's simulations (less the measured reuse) at the 2-worker rate."""
        c = load_config(ROOT / path)
        sims_needed = c.gp.population * c.gp.generations * c.cases.count * (1 - reuse)
        return sims_needed * (c.task.duration / config.task.duration) / rate2

    fig["table1_projected_min"] = projected("configs/lamp_hop_table1.yaml") / 60
    fig["tuned_projected_min"] = projected("configs/lamp_hop_tuned.yaml") / 60

    mujoco_rows = mujoco_figures(config, ramped, evolved, fig, n_pop, repeat, reuse)
    recipe_rows = recipe_figures(evolved, fig, repeat)
    print("a whole run on each backend...", flush=True)
    run_rows = run_figures(fig, args.quick)

    floor = fig["floor_ms"]
    rows = [
        ("physics floor (constant controller, minimum engine calls)", f"{floor:7.2f} ms/sim", "1.00 x floor"),
        ("luxogp path, constant controller (same motion as floor)", f"{fig['luxogp_constant_ms']:7.2f} ms/sim",
         f"{fig['luxogp_constant_ms'] / floor:.2f} x floor"),
        (f"luxogp path, ramped half-and-half population ({n_pop})", f"{fig['luxogp_ramped_ms']:7.2f} ms/sim",
         f"{fig['luxogp_ramped_ms'] / floor:.2f} x floor"),
        (f"luxogp path, evolved trees ({len(evolved)})", f"{fig['luxogp_evolved_ms']:7.2f} ms/sim",
         f"{fig['luxogp_evolved_ms'] / floor:.2f} x floor"),
        ("plain-Python task and backend (adapters), evolved trees", f"{fig['plain_evolved_ms']:7.2f} ms/sim",
         f"{fig['plain_evolved_ms'] / fig['luxogp_evolved_ms']:.2f} x fast path"),
        (f"reference (gp.compile, per-joint calls), {n_ref} ramped", f"{fig['reference_ramped_ms']:7.2f} ms/sim",
         f"luxogp {fig['reference_ramped_ms'] / fig['luxogp_ramped_subset_ms']:.2f} x faster"),
        ("throughput, 1 worker process", f"{rate1:7.1f} sims/s", ""),
        ("throughput, 2 worker processes", f"{rate2:7.1f} sims/s", f"{fig['scaling_2']:.2f} x 1 worker"),
        ("peak memory per worker", f"{fig['peak_rss_worker_mib']:7.1f} MiB", ""),
        (f"configs/lamp_hop_quick_scratch.yaml wall time{' (reduced: --quick)' if args.quick else ''}",
         f"{quick_wall:7.1f} s", f"reuse {100 * reuse:.0f} % of individuals"),
        ("configs/lamp_hop_table1.yaml, projected", f"{fig['table1_projected_min']:7.1f} min", "2 workers"),
        ("configs/lamp_hop_tuned.yaml, projected", f"{fig['tuned_projected_min']:7.1f} min", "2 workers"),
    ]
    rows += mujoco_rows + recipe_rows + run_rows
    width = max(len(r[0]) for r in rows)
    for name, value, ratio in rows:
        print(f"  {name:<{width}}  {value:>16}  {ratio}")
    if args.json:
        args.json.write_text(json.dumps(fig, indent=2))


if __name__ == "__main__":
    main()
