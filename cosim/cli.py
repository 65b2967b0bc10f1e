"""The `cosim` command: a thin layer over the Python API. Exit codes: 0 ok, 1 internal error, 2 bad input."""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
from pathlib import Path

from .errors import CosimError, UserError

log = logging.getLogger("cosim")


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="cosim", description="Vehicle-pursuit co-simulation (SUMO + own ego + MPC)")
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("run", help="run one scenario and write its outputs")
    r.add_argument("scenario", type=Path)
    r.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario key, e.g. --set seed=3 --set target.speed_factor=0.5")
    r.add_argument("--out", type=Path, default=None, help="output directory (default: output.dir or runs/<name>)")
    r.add_argument("--video", action="store_true", help="also write an MP4 (camera beside a top-down map)")
    r.add_argument("--no-progress", action="store_true")

    sub.add_parser("networks", help="list the available networks")

    rd = sub.add_parser("render", help="render the ego camera at one moment of a scenario")
    rd.add_argument("scenario", type=Path)
    rd.add_argument("--at", type=float, required=True, metavar="SECONDS")
    rd.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    rd.add_argument("--out", type=Path, default=None)

    b = sub.add_parser("bench", help="benchmarks printing one JSON line")
    b.add_argument("what", choices=["mpc", "render", "batch", "env", "augment", "policy"])
    b.add_argument("--json", action="store_true", help="print JSON (the default; kept for scripts)")
    b.add_argument("--steps", type=int, default=None, help="steps or frames to time (default: each bench's own)")
    b.add_argument("--network", default=None, help="network to time on (default: each bench's own)")

    c = sub.add_parser("collect", help="MPC-labelled driving data from a suite (cameras, depth, world, labels)")
    c.add_argument("suite", type=Path)
    c.add_argument("--out", type=Path, required=True, help="dataset folder (resumable: rerun the same command)")
    c.add_argument("--workers", type=int, default=1, help="parallel episodes (default 1)")
    c.add_argument("--every", type=int, default=1, help="record every N-th control step (default 1)")
    c.add_argument("--driver", default=None, metavar="CHECKPOINT_DIR",
                   help="a learned policy drives (pose/ and control/ inside); the MPC labels (DAgger-style)")
    c.add_argument("--backend", choices=["local", "ray"], default="local", help="default local")
    c.add_argument("--no-progress", action="store_true")

    d = sub.add_parser("data", help="inspect a dataset folder")
    d.add_argument("what", choices=["info"])
    d.add_argument("folder", type=Path)

    a = sub.add_parser("augment", help="novel off-trajectory views of a collected dataset (128x128 + labels)")
    a.add_argument("data", type=Path)
    a.add_argument("--out", type=Path, required=True)
    a.add_argument("--method", choices=["warp", "rerender", "none", "three_camera"], default="warp",
                   help="warp: the paper's depth warp; rerender: exact offset views; none: on-trajectory only; "
                        "three_camera: the rig's two side cameras beside the centre one (Bojarski et al.)")
    a.add_argument("--views-fast", type=int, default=32, help="views per frame when the target is > 6 m/s (32)")
    a.add_argument("--views-slow", type=int, default=22, help="views per frame otherwise (22)")
    a.add_argument("--lateral-step", type=float, default=0.2, help="m between views of the lateral sweep (0.2)")
    a.add_argument("--seed", type=int, default=0)
    a.add_argument("--workers", type=int, default=1, help="parallel episodes (default 1)")

    ea = sub.add_parser("eval-augment", help="PSNR/SSIM of warp against rerender on collected frames")
    ea.add_argument("data", type=Path)
    ea.add_argument("--frames", type=int, default=6, help="moments to score (default 6)")
    ea.add_argument("--figure", type=Path, default=None, help="also write the comparison figure (PNG)")
    ea.add_argument("--episode", type=int, default=0, help="which collected episode (its index, default 0)")
    ea.add_argument("--json", action="store_true", help="print JSON (the default)")

    t = sub.add_parser("train", help="train the PoseCNN or the ControlMLP on an augmented dataset")
    t.add_argument("kind", choices=["pose", "control"])
    t.add_argument("--data", type=Path, required=True)
    t.add_argument("--out", type=Path, required=True, help="run folder (resumable: rerun the same command)")
    t.add_argument("--epochs", type=int, default=120, help="default 120 (the released schedule)")
    t.add_argument("--batch-size", type=int, default=256)
    t.add_argument("--backbone", choices=["alexnet", "compact"], default="alexnet", help="pose only")
    t.add_argument("--lr-milestones", type=int, nargs="*", default=[20, 75], help="epochs where lr drops")
    t.add_argument("--max-minutes", type=float, default=None, help="stop cleanly after this long")
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--threads", type=int, default=0, help="torch CPU threads (0: torch's default)")
    t.add_argument("--device", choices=["auto", "cpu", "cuda"], default="auto",
                   help="auto: a GPU when torch sees one, else the CPU (deterministic there) (default auto)")
    t.add_argument("--no-progress", action="store_true")

    rp = sub.add_parser("reproduce", help="the paper's comparison end to end: collect, augment, train, evaluate, "
                                          "report (resumable: rerun the same command)")
    rp.add_argument("--preset", choices=["small", "paper", "tiny"], default="small",
                    help="small: <= 60 min on a 2-core CPU; paper: the paper's sizes; tiny: a smoke test "
                         "(default small)")
    rp.add_argument("--out", type=Path, required=True, help="reproduction folder (report.md, tables.json)")
    rp.add_argument("--methods", nargs="+", default=None, metavar="METHOD",
                    help="only these rows (and what they build on); default: all")
    rp.add_argument("--no-progress", action="store_true", help="no stage lines on stderr")

    bt = sub.add_parser("batch", help="run a suite of episodes")
    bt.add_argument("suite", type=Path)
    bt.add_argument("--workers", type=int, default=1)
    bt.add_argument("--backend", choices=["local", "ray"], default="local")
    bt.add_argument("--ray-address", default=None)
    bt.add_argument("--out", type=Path, default=None)
    bt.add_argument("--no-progress", action="store_true")
    return p


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    logging.basicConfig(level=os.environ.get("COSIM_LOG_LEVEL", "WARNING"), format="%(levelname)s %(name)s: %(message)s")
    try:
        return _dispatch(args)
    except UserError as exc:
        print(f"cosim: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("cosim: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `cosim networks | head`: the reader left; not an error of ours
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except CosimError as exc:
        print(f"cosim: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except Exception as exc:  # internal error: one line, traceback only on request
        if os.environ.get("COSIM_DEBUG"):
            raise
        print(f"cosim: internal error: {type(exc).__name__}: {exc} (set COSIM_DEBUG=1 for a traceback)",
              file=sys.stderr)
        return 1


def _dispatch(args) -> int:
    if args.command == "run":
        return _cmd_run(args)
    if args.command == "networks":
        from .networks import format_network_table, list_networks, network_stats

        print(format_network_table([network_stats(ref.path, name=ref.name) for ref in list_networks()]))
        return 0
    if args.command == "render":
        return _cmd_render(args)
    if args.command == "bench":
        return _cmd_bench(args)
    if args.command == "batch":
        from .batch import run_batch_cli

        return run_batch_cli(args)
    if args.command == "reproduce":
        from .learning.reproduce import reproduce

        print(json.dumps(reproduce(args.preset, args.out, progress=not args.no_progress, methods=args.methods)))
        return 0
    if args.command in ("collect", "data", "augment", "eval-augment", "train"):
        return _cmd_learning(args)
    raise AssertionError(args.command)


def _cmd_run(args) -> int:
    from .runner import default_out_dir, run
    from .scenario import load_scenario

    overrides = list(args.overrides)
    if args.video:
        overrides.append("output.video=true")
    scenario = load_scenario(args.scenario, overrides)
    out = args.out or default_out_dir(scenario)
    result = run(scenario, out, progress=not args.no_progress and sys.stderr.isatty())
    s = result.summary
    print(json.dumps({k: s[k] for k in ("status", "route_completion", "route_completion_distance",
                                         "infraction_score", "driving_score", "mte", "cd", "collisions",
                                         "lane_invasions", "mpc_failures", "seed") if k in s}))
    print(f"wrote {Path(out).resolve()}", file=sys.stderr)
    return 0


def _cmd_render(args) -> int:
    from .scenario import load_scenario
    from .loop import render_moment

    scenario = load_scenario(args.scenario, list(args.overrides))
    out = args.out or Path("renders") / scenario.name
    for path in render_moment(scenario, args.at, out):
        print(path)
    return 0


def _cmd_learning(args) -> int:
    if args.command == "collect":
        from .learning.collect import collect

        result = collect(args.suite, args.out, workers=args.workers, every_frames=args.every, driver=args.driver,
                         backend=args.backend, progress=not args.no_progress)
        print(json.dumps(result))
        return 0 if not result["failed"] else 1
    if args.command == "data":
        from .learning.collect import data_info

        print(json.dumps(data_info(args.folder), indent=1))
        return 0
    if args.command == "augment":
        from .learning.augment import AugmentConfig
        from .learning.pipeline import augment_dataset

        from .errors import FieldError

        try:
            cfg = AugmentConfig(views_fast=args.views_fast, views_slow=args.views_slow,
                                lateral_step_m=args.lateral_step)
        except FieldError as exc:
            flag = {"views_fast": "--views-fast", "views_slow": "--views-slow",
                    "lateral_step_m": "--lateral-step"}.get(exc.field, exc.field)
            raise UserError(f"{flag}: {exc.detail}") from None
        print(json.dumps(augment_dataset(args.data, args.out, args.method, cfg, seed=args.seed,
                                          workers=args.workers)))
        return 0
    if args.command == "eval-augment":
        from .learning.pipeline import eval_augment

        print(json.dumps(eval_augment(args.data, frames=args.frames, figure=args.figure, episode=args.episode),
                         default=str))
        return 0
    from .learning.dataset import read_manifest
    from .learning.train import TrainConfig, train

    kind = read_manifest(args.data).kind
    if kind != "cosim-augmented":
        raise UserError(f"{args.data}: a {kind} dataset; train reads what cosim augment writes "
                        f"(cosim augment {args.data} --out AUG)")
    milestones = tuple(args.lr_milestones)
    factors = tuple(10.0 ** -(i + 1) if i < 1 else 10.0 ** -3 for i in range(len(milestones)))
    cfg = TrainConfig(epochs=args.epochs, batch_size=args.batch_size, backbone=args.backbone,
                      lr_milestones_epochs=milestones, lr_factors=factors, max_minutes=args.max_minutes,
                      seed=args.seed, num_threads=args.threads, device=args.device)
    result = train(args.kind, args.data, args.out, cfg, progress=not args.no_progress)
    print(json.dumps(result.__dict__ if hasattr(result, "__dict__") else result, default=str))
    return 0


def _cmd_bench(args) -> int:
    from . import bench

    fn = {"mpc": bench.bench_mpc, "render": bench.bench_render, "batch": bench.bench_batch,
          "env": bench.bench_env, "augment": bench.bench_augment, "policy": bench.bench_policy}[args.what]
    kwargs = {k: v for k, v in (("steps", args.steps), ("network", args.network)) if v is not None}
    result = fn(**kwargs)
    print(json.dumps(result, sort_keys=True))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
