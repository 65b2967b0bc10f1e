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


class _HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Every option's help ends with its default, unless the text already names it (tests/test_cli.py
    checks that every option of every subcommand has help that does)."""

    def _get_help_string(self, action):
        text = action.help or ""
        if (not action.option_strings or action.required or action.default is argparse.SUPPRESS
                or action.default is None or "default" in text.lower()):
            return text
        default = action.default
        if default is False and action.nargs == 0:
            default = "off"
        elif isinstance(default, (list, tuple)):
            default = " ".join(str(v) for v in default) or "none"
        return f"{text} (default: {str(default).replace('%', '%%')})"


class _Parser(argparse.ArgumentParser):
    """Subparsers inherit the class (argparse's add_subparsers), so all of them get the formatter."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", _HelpFormatter)
        super().__init__(*args, **kwargs)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="cosim", description="Vehicle-pursuit co-simulation (SUMO + own ego + MPC). "
                                          "`cosim` alone prints this help (exit 2); `cosim COMMAND -h` a command's.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    r = sub.add_parser("run", help="run one scenario and write its outputs")
    r.add_argument("scenario", type=Path, help="scenario YAML file (a suite goes to `cosim batch`)")
    r.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario key, e.g. --set seed=3 --set target.speed_factor=0.5")
    r.add_argument("--out", type=Path, default=None, help="output directory (default: output.dir or runs/<name>)")
    r.add_argument("--video", action="store_true", help="also write an MP4 (camera beside a top-down map)")
    r.add_argument("--no-progress", action="store_true",
                   help="no progress bar (terminal) or progress lines (otherwise) on stderr")

    nw = sub.add_parser("networks", help="list the available networks, or import one from OpenStreetMap",
                        description="Without an action: every network scenarios can name, with its size and how "
                                    "long random routes last; those a default pursuit cannot run on are listed "
                                    "apart with the reason. docs/networks.md.")
    nw_sub = nw.add_subparsers(dest="networks_action", metavar="ACTION",
                               help="optional; import: see `cosim networks import -h` (none: list the networks)")
    imp = nw_sub.add_parser("import", help="turn an OpenStreetMap export into a network scenarios name as user:NAME",
                            description="Runs netconvert with options that suit pursuit and stores the network "
                                        "in the user networks folder ($COSIM_NETWORKS_DIR, else "
                                        "~/.local/share/cosim/networks); docs/networks.md says how to export an area.")
    imp.add_argument("osm", type=Path, metavar="FILE.osm", help="an OpenStreetMap XML export (map.osm)")
    imp.add_argument("--name", required=True, help="the network's name: scenarios then say network: user:NAME")
    imp.add_argument("--force", action="store_true", help="replace an earlier import of the same name")

    rd = sub.add_parser("render", help="render the ego camera at one moment of a scenario")
    rd.add_argument("scenario", type=Path, help="scenario YAML file")
    rd.add_argument("--at", type=float, required=True, metavar="SECONDS", help="the moment to render, in seconds")
    rd.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                    help="override a scenario key, as for `cosim run` (default: none)")
    rd.add_argument("--out", type=Path, default=None, help="output folder (default: renders/<scenario name>)")

    b = sub.add_parser("bench", help="benchmarks printing one JSON line")
    b.add_argument("what", metavar="BENCH", help="which benchmark: %(choices)s", choices=["mpc", "render", "batch", "env", "augment", "policy", "lidar", "stereo"])
    b.add_argument("--json", action="store_true",
                   help="accepted for scripts; the output is always one JSON line (default: JSON)")
    b.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="as for `cosim run`: network=... for every bench; other scenario keys for mpc and env "
                        "(default: each bench's own scenario)")
    b.add_argument("--no-progress", action="store_true", help="no progress on stderr while a bench runs an episode")
    b.add_argument("--steps", type=int, default=None, help="steps or frames to time (default: each bench's own)")
    b.add_argument("--network", default=None, help="network to time on, same as --set network=... "
                                                   "(default: each bench's own)")

    c = sub.add_parser("collect", help="MPC-labelled driving data from a suite (cameras, depth, world, labels)")
    c.add_argument("suite", type=Path, help="suite YAML file: the episodes to record")
    c.add_argument("--out", type=Path, required=True, help="dataset folder (resumable: rerun the same command)")
    c.add_argument("--workers", type=int, default=1, help="parallel episodes (default 1)")
    c.add_argument("--every", type=int, default=1, help="record every N-th control step (default 1)")
    c.add_argument("--driver", default=None, metavar="CHECKPOINT_DIR",
                   help="a learned policy drives (pose/ and control/ inside); the MPC labels (DAgger-style) "
                        "(default: the MPC drives)")
    c.add_argument("--driver-track", action="store_true",
                   help="the learned driver holds its pose where the camera cannot see the target "
                        "(controller.policy.track, docs/learning.md)")
    c.add_argument("--backend", choices=["local", "ray"], default="local",
                   help="where episodes run: local processes or Ray")
    c.add_argument("--label-source", choices=["ground_truth", "lidar"], default=None,
                   help="the MPC expert's target pose and the stored label: simulator truth or the LiDAR "
                        "detector (default: the suite's perception, i.e. ground_truth)")
    c.add_argument("--depth-source", choices=["ground_truth", "sgbm"], default="ground_truth",
                   help="depth stored as depth_png: the renderer's or SGBM stereo (then GT is kept beside)")
    c.add_argument("--no-progress", action="store_true", help="no progress bar or lines on stderr")

    d = sub.add_parser("data", help="inspect dataset folders, or merge augmented ones (DAgger's aggregation)")
    d.add_argument("what", metavar="ACTION", choices=["info", "merge"],
                   help="info: frames, episodes, networks, size of one folder; merge: several augmented folders "
                        "into --out, episode ids kept distinct")
    d.add_argument("folder", type=Path, nargs="+", help="dataset folder(s) (what cosim collect or augment wrote)")
    d.add_argument("--out", type=Path, default=None, help="merge only: the merged augmented folder, resumable (default: none; merge needs it)")

    a = sub.add_parser("augment", help="novel off-trajectory views of a collected dataset (128x128 + labels)")
    a.add_argument("data", type=Path, help="dataset folder written by cosim collect")
    a.add_argument("--out", type=Path, required=True, help="augmented dataset folder")
    a.add_argument("--method", choices=["warp", "rerender", "none", "three_camera"], default="warp",
                   help="warp: the paper's depth warp; rerender: exact offset views; none: on-trajectory only; "
                        "three_camera: the rig's two side cameras beside the centre one (Bojarski et al.)")
    a.add_argument("--views-fast", type=int, default=32, help="views per frame when the target is > 6 m/s")
    a.add_argument("--views-slow", type=int, default=22, help="views per frame otherwise")
    a.add_argument("--lateral-step", type=float, default=0.2, help="m between views of the lateral sweep")
    a.add_argument("--yaw-std", type=float, default=0.05, help="rad, std of each view's yaw offset (released: 0.05)")
    a.add_argument("--longitudinal-std", type=float, default=2.0 / 3.0,
                   help="m, std of each view's forward offset (released: 2/3)")
    a.add_argument("--edge-views", type=int, default=0,
                   help="of each frame's non-identity views, this many turn the ego to put the target near the "
                        "crop's edge (not in the paper; default 0)")
    a.add_argument("--edge-bearing", type=float, nargs=2, default=(30.0, 50.0), metavar=("LO", "HI"),
                   help="deg, the edge views' target bearing is drawn from U(LO, HI) (default 30 50)")
    a.add_argument("--edge-max-yaw", type=float, default=0.3,
                   help="rad, the largest turn of an edge view (default 0.3: the crop stays inside the frame)")
    a.add_argument("--seed", type=int, default=0, help="seed of the view sampling")
    a.add_argument("--workers", type=int, default=1, help="parallel episodes (default 1)")
    a.add_argument("--depth-source", choices=["stored", "sgbm", "ground_truth"], default="stored",
                   help="depth the warp uses: the collected depth_png (default), SGBM on the stored stereo pair, "
                        "or ground truth (kept beside SGBM when collected with --depth-source sgbm)")
    a.add_argument("--no-progress", action="store_true", help="no progress lines on stderr")

    v = sub.add_parser("visibility", help="a head that says whether the target is in the policy image (not in the paper)")
    vs = v.add_subparsers(dest="visibility_command", metavar="ACTION")
    vd = vs.add_parser("data", help="frames as collected (visible) and re-rendered without the target (not visible)")
    vd.add_argument("data", type=Path, help="dataset folder written by cosim collect")
    vd.add_argument("--out", type=Path, required=True, help="visibility dataset folder (resumable)")
    vd.add_argument("--every", type=int, default=2, help="use every N-th collected frame (default 2)")
    vd.add_argument("--workers", type=int, default=1, help="parallel episodes (default 1)")
    vd.add_argument("--no-progress", action="store_true", help="no progress lines on stderr")
    vt = vs.add_parser("train", help="fit the head on a frozen PoseCNN's features")
    vt.add_argument("data", type=Path, nargs="+", help="visibility dataset folder(s) (cosim visibility data)")
    vt.add_argument("--pose", type=Path, required=True, help="the PoseCNN checkpoint (file or training folder)")
    vt.add_argument("--out", type=Path, required=True, help="folder for best.pt and metrics.json")
    vt.add_argument("--steps", type=int, default=300, help="full-batch Adam steps (default 300)")
    vt.add_argument("--lr", type=float, default=1e-2, help="Adam learning rate (default 1e-2)")
    vt.add_argument("--seed", type=int, default=0, help="seed of the initialisation and the episode split (default 0)")
    vt.add_argument("--no-progress", action="store_true", help="no progress lines on stderr")

    ed = sub.add_parser("eval-detector", help="Table III: detector error on LiDAR / SGBM / GT-depth point clouds")
    ed.add_argument("suite", type=Path, help="suite YAML file: the episodes to evaluate on")
    ed.add_argument("--out", type=Path, required=True, help="folder for table3.md, table3.json, samples.csv")
    ed.add_argument("--every", type=int, default=5, help="evaluate every N-th frame of each episode (default 5)")
    ed.add_argument("--figure", type=Path, default=None, help="also write a top-down point-cloud figure (PNG) (default: none)")
    ed.add_argument("--seed", type=int, default=0, help="seeds the sampled gaps (default 0)")
    ed.add_argument("--no-progress", action="store_true", help="no progress on stderr")

    ea = sub.add_parser("eval-augment", help="PSNR/SSIM of warp against rerender on collected frames")
    ea.add_argument("data", type=Path, help="dataset folder written by cosim collect")
    ea.add_argument("--frames", type=int, default=6, help="moments to score (default 6)")
    ea.add_argument("--figure", type=Path, default=None, help="also write the comparison figure (PNG) (default: none)")
    ea.add_argument("--episode", type=int, default=0, help="which collected episode (its index, default 0)")
    ea.add_argument("--json", action="store_true", help="accepted for scripts; the output is always JSON (default: JSON)")

    t = sub.add_parser("train", help="train the PoseCNN or the ControlMLP on an augmented dataset")
    t.add_argument("kind", metavar="MODEL", choices=["pose", "control"],
                   help="pose: the PoseCNN (image -> target pose); control: the ControlMLP (pose -> controls)")
    t.add_argument("--data", type=Path, required=True, help="augmented dataset folder (cosim augment)")
    t.add_argument("--out", type=Path, required=True, help="run folder (resumable: rerun the same command)")
    t.add_argument("--epochs", type=int, default=120, help="default 120 (the released schedule)")
    t.add_argument("--batch-size", type=int, default=256, help="samples per batch")
    t.add_argument("--backbone", choices=["alexnet", "compact"], default="alexnet", help="pose only")
    t.add_argument("--lr", type=float, default=1e-3, help="base learning rate of Adam (released: 1e-3)")
    t.add_argument("--lr-milestones", type=int, nargs="*", default=[20, 75], help="epochs where lr drops")
    t.add_argument("--max-minutes", type=float, default=None, help="stop cleanly after this long (default: no limit)")
    t.add_argument("--seed", type=int, default=0, help="seed of initialisation, split and batch order")
    t.add_argument("--threads", type=int, default=0, help="torch CPU threads; 0: torch's own choice (default: 0)")
    t.add_argument("--device", choices=["auto", "cpu", "cuda"], default="auto",
                   help="auto: a GPU when torch sees one, else the CPU (deterministic there) (default auto)")
    t.add_argument("--init", type=Path, default=None, metavar="CHECKPOINT",
                   help="start from these weights (same model kind and backbone): fine-tuning (default: random)")
    t.add_argument("--balance-yaw", action="store_true",
                   help="weight training samples against how common their target yaw is: rare large yaws "
                        "(U-turns) count for more (TrainConfig.balance_yaw; not in the paper)")
    t.add_argument("--wrap-yaw", action="store_true",
                   help="pose: square the yaw error wrapped into [-pi, pi), so that a target facing the ego "
                        "(yaw near +-pi) is not pulled towards 0 (TrainConfig.wrap_yaw; not in the paper)")
    t.add_argument("--no-progress", action="store_true", help="no progress bar or lines on stderr")

    rp = sub.add_parser("reproduce", help="the paper's comparison end to end: collect, augment, train, evaluate, "
                                          "report (resumable: rerun the same command)")
    rp.add_argument("--preset", choices=["small", "paper", "tiny"], default="small",
                    help="small: <= 60 min on a 2-core CPU; paper: the paper's sizes; tiny: a smoke test "
                         "(default small)")
    rp.add_argument("--out", type=Path, required=True, help="reproduction folder (report.md, tables.json)")
    rp.add_argument("--methods", nargs="+", default=None, metavar="METHOD",
                    help="only these rows (and what they build on); default: all")
    rp.add_argument("--workers", type=int, default=None,
                    help="parallel episodes in collection and evaluation (default: the preset's)")
    rp.add_argument("--backend", choices=["local", "ray"], default="local",
                    help="where episodes run: local processes or a Ray cluster (default local)")
    rp.add_argument("--ray-address", default=None, help="Ray cluster address (default: start a local one)")
    rp.add_argument("--no-progress", action="store_true", help="no stage lines on stderr")

    bt = sub.add_parser("batch", help="run a suite of episodes")
    bt.add_argument("suite", type=Path, help="suite YAML file (see docs/batch.md)")
    bt.add_argument("--workers", type=int, default=1, help="episodes run in parallel")
    bt.add_argument("--backend", choices=["local", "ray"], default="local",
                    help="where episodes run: local processes or Ray")
    bt.add_argument("--ray-address", default=None, help="Ray cluster address (default: start a local Ray)")
    bt.add_argument("--out", type=Path, default=None, help="output folder (default: runs/batch/<suite name>)")
    bt.add_argument("--no-progress", action="store_true",
                    help="no progress bar (terminal) or progress lines (otherwise) on stderr")
    bt.add_argument("--max-episodes", type=int, default=None, metavar="N",
                    help="run a suite of more episodes than the usual limit, up to N (default: 10000, "
                         "docs/batch.md)")
    return p


def main(argv=None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    from .outputs import current_command, set_command

    set_command(sys.argv[1:] if argv is None else argv)  # recorded in output markers and resume hints
    if args.command is None:  # `cosim` alone: the help, as a usage error
        parser.print_help(sys.stderr)
        return 2
    logging.basicConfig(level=os.environ.get("COSIM_LOG_LEVEL", "WARNING"), format="%(levelname)s %(name)s: %(message)s")
    try:
        return _dispatch(args)
    except UserError as exc:
        print(f"cosim: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"cosim: interrupted; {_RESUME.get(args.command, 'run it again with')}: {current_command()}",
              file=sys.stderr)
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


# What Ctrl-C says: resumable commands continue where they stopped when run again.
_RESUME = {name: "to resume, run the same command" for name in ("batch", "collect", "augment", "train", "reproduce",
                                                                      "visibility")}
_RESUME["run"] = "nothing was written; to run it, use the same command"


def _dispatch(args) -> int:
    if args.command == "run":
        return _cmd_run(args)
    if args.command == "networks":
        from .networks import format_network_listing, list_networks

        if args.networks_action == "import":
            from .osm import import_osm

            ref = import_osm(args.osm, args.name, replace=args.force)
            print(format_network_listing([ref]))
            print(f"stored in {ref.path.parent}; scenarios name it network: {ref.name}")
            return 0
        print(format_network_listing(list_networks()))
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

        print(json.dumps(reproduce(args.preset, args.out, progress=not args.no_progress, methods=args.methods,
                                   workers=args.workers, backend=args.backend, ray_address=args.ray_address)))
        return 0
    if args.command in ("collect", "data", "augment", "eval-augment", "train", "visibility"):
        return _cmd_learning(args)
    if args.command == "eval-detector":
        from .eval_detector import EvalConfig, evaluate_suite

        result = evaluate_suite(args.suite, args.out, EvalConfig(every_frames=args.every, seed=args.seed),
                                progress=not args.no_progress, figure=args.figure)
        print(json.dumps(result))
        return 0
    raise AssertionError(args.command)


def _cmd_run(args) -> int:
    from .runner import default_out_dir, run
    from .scenario import load_scenario

    overrides = list(args.overrides)
    if args.video:
        overrides.append("output.video=true")
    scenario = load_scenario(args.scenario, overrides)
    out = args.out or default_out_dir(scenario)
    result = run(scenario, out, progress=not args.no_progress)
    s = result.summary
    print(json.dumps({k: s[k] for k in ("status", "route_completion", "route_completion_distance",
                                         "infraction_score", "driving_score", "mte", "cd", "collisions",
                                         "lane_invasions", "mpc_failures", "seed") if k in s}))
    taken = args.out is None and not scenario.output.dir and Path(out).name != scenario.title
    print(f"wrote {Path(out).resolve()}" + (f" (runs/{scenario.title} holds an earlier result)" if taken else ""),
          file=sys.stderr)
    return 0


def _cmd_render(args) -> int:
    from .scenario import load_scenario
    from .loop import render_moment

    from .outputs import check_folder

    scenario = load_scenario(args.scenario, list(args.overrides))
    out = args.out or Path("renders") / scenario.title
    check_folder(out, "render")  # before the episode steps to --at; render_moment opens it after
    for path in render_moment(scenario, args.at, out):
        print(path)
    return 0


def _cmd_learning(args) -> int:
    if args.command == "collect":
        from .learning.collect import collect

        result = collect(args.suite, args.out, workers=args.workers, every_frames=args.every, driver=args.driver,
                         backend=args.backend, progress=not args.no_progress, label_source=args.label_source,
                         depth_source=args.depth_source, driver_track=args.driver_track)
        print(json.dumps(result))
        return 0 if not result["failed"] else 1
    if args.command == "data":
        if args.what == "info":
            if len(args.folder) != 1 or args.out is not None:
                raise UserError("data info: give one dataset folder and no --out")
            from .learning.collect import data_info

            print(json.dumps(data_info(args.folder[0]), indent=1))
            return 0
        if args.out is None or len(args.folder) < 2:
            raise UserError("data merge: give two or more augmented dataset folders and --out MERGED")
        from .learning.dataset import merge_datasets, read_manifest
        from .outputs import open_folder

        for src in args.folder:  # before anything is written
            kind = read_manifest(src).kind
            if kind != "cosim-augmented":
                raise UserError(f"{src}: a {kind} dataset; merge reads what cosim augment writes")
        if any(Path(src).resolve() == args.out.resolve() for src in args.folder):
            raise UserError(f"--out {args.out}: is one of the folders to merge")
        open_folder(args.out, "merge")
        merged = merge_datasets(args.folder, args.out)
        print(json.dumps({"out": str(args.out), "sources": len(args.folder), "episodes": len(merged.episodes),
                          "samples": int(sum(int(sh["n"]) for sh in merged.shards))}))
        return 0
    if args.command == "augment":
        from .learning.augment import AugmentConfig
        from .learning.pipeline import augment_dataset

        from .errors import FieldError

        try:
            cfg = AugmentConfig(views_fast=args.views_fast, views_slow=args.views_slow,
                                lateral_step_m=args.lateral_step, yaw_std_rad=args.yaw_std,
                                longitudinal_std_m=args.longitudinal_std, edge_views=args.edge_views,
                                edge_bearing_deg=tuple(args.edge_bearing), edge_max_yaw_rad=args.edge_max_yaw)
        except FieldError as exc:
            flag = {"views_fast": "--views-fast", "views_slow": "--views-slow", "lateral_step_m": "--lateral-step",
                    "yaw_std_rad": "--yaw-std", "longitudinal_std_m": "--longitudinal-std",
                    "edge_views": "--edge-views", "edge_bearing_deg": "--edge-bearing",
                    "edge_max_yaw_rad": "--edge-max-yaw"}.get(exc.field, exc.field)
            raise UserError(f"{flag}: {exc.detail}") from None
        print(json.dumps(augment_dataset(args.data, args.out, args.method, cfg, seed=args.seed,
                                          workers=args.workers, depth_source=args.depth_source,
                                          progress=not args.no_progress)))
        return 0
    if args.command == "visibility":
        from .learning.visibility import make_visibility_data, train_visibility

        if args.visibility_command == "data":
            print(json.dumps(make_visibility_data(args.data, args.out, every=args.every, workers=args.workers,
                                                  progress=not args.no_progress)))
            return 0
        if args.visibility_command == "train":
            print(json.dumps(train_visibility(args.data, args.pose, args.out, steps=args.steps, lr=args.lr,
                                              seed=args.seed, progress=not args.no_progress)))
            return 0
        raise UserError("cosim visibility: give an action, data or train (cosim visibility --help)")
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
    cfg = TrainConfig(epochs=args.epochs, batch_size=args.batch_size, backbone=args.backbone, lr=args.lr,
                      lr_milestones_epochs=milestones, lr_factors=factors, max_minutes=args.max_minutes,
                      seed=args.seed, num_threads=args.threads, device=args.device,
                      init_from=None if args.init is None else str(args.init), balance_yaw=args.balance_yaw,
                      wrap_yaw=args.wrap_yaw)
    result = train(args.kind, args.data, args.out, cfg, progress=not args.no_progress)
    print(json.dumps(result.__dict__ if hasattr(result, "__dict__") else result, default=str))
    return 0


def _cmd_bench(args) -> int:
    from . import bench

    fn = {"mpc": bench.bench_mpc, "render": bench.bench_render, "batch": bench.bench_batch,
          "env": bench.bench_env, "augment": bench.bench_augment, "policy": bench.bench_policy,
          "lidar": bench.bench_lidar, "stereo": bench.bench_stereo}[args.what]
    from .scenario import parse_override

    overrides = dict(parse_override(o) for o in args.overrides)
    network = overrides.pop("network", args.network)
    if overrides and args.what not in ("mpc", "env"):
        raise UserError(f"--set {next(iter(overrides))}: bench {args.what} takes only --set network=...")
    kwargs = {k: v for k, v in (("steps", args.steps), ("network", network)) if v is not None}
    if args.what in ("mpc", "env"):
        kwargs.update(overrides=overrides, progress=not args.no_progress)
    result = fn(**kwargs)
    print(json.dumps(result, sort_keys=True))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
