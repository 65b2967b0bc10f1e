"""learning/: the dataset format, the two networks and the learned components in the loop (no training)."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from cosim.ego import Control, EgoState
from cosim.errors import ScenarioError, UserError
from cosim.learning import dataset as D
from cosim.world import Observation, VehicleState, WorldSnapshot

torch = pytest.importorskip("torch")

from cosim.learning.models import (IMAGENET_MEAN, IMAGENET_STD, ControlMLP, PoseCNN, build_model,  # noqa: E402
                                   count_parameters)
from cosim.learning.policy import (ControlOnlyController, PolicyController, PoseCNNPerception,  # noqa: E402
                                   bench_policy_inference)


@pytest.fixture(autouse=True)
def _one_thread():
    prev = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(prev)


def _one_line_error(excinfo, *names):
    text = str(excinfo.value)
    assert "\n" not in text, text
    for name in names:
        assert str(name) in text, text
    assert isinstance(excinfo.value, UserError)


# ------------------------------------------------------------------------------------ importing


def test_importing_cosim_and_the_dataset_module_does_not_import_torch():
    code = ("import sys, cosim, cosim.learning, cosim.learning.dataset; "
            "import cosim.controllers; print('torch' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


# --------------------------------------------------------------------------------------- models


def test_pose_cnn_alexnet_has_the_released_shapes():
    model = PoseCNN("alexnet")
    convs = [m for m in model.features if isinstance(m, torch.nn.Conv2d)]
    assert [(c.in_channels, c.out_channels, c.kernel_size[0], c.stride[0]) for c in convs] == [
        (3, 64, 11, 4), (64, 192, 5, 1), (192, 384, 3, 1), (384, 256, 3, 1), (256, 256, 3, 1)]
    assert sum(isinstance(m, torch.nn.MaxPool2d) for m in model.features) == 3
    assert count_parameters(model.features) == 2_469_696  # torchvision AlexNet().features
    assert count_parameters(model.head) == 258 * 64 + 64 + 64 * 3 + 3
    assert count_parameters(model) == 2_486_467
    x = torch.zeros(2, 3, 128, 128)
    assert model.features(x).shape == (2, 256, 3, 3)
    images = torch.randint(0, 256, (2, 128, 128, 3), dtype=torch.uint8)
    assert model(images, torch.rand(2, 2)).shape == (2, 3)


def test_pose_cnn_compact_is_small_and_gives_poses():
    model = PoseCNN("compact")
    assert 300_000 <= count_parameters(model) <= 600_000
    images = torch.randint(0, 256, (3, 128, 128, 3), dtype=torch.uint8)
    out = model(images, torch.rand(3, 2) * 10)
    assert out.shape == (3, 3) and torch.isfinite(out).all()
    with pytest.raises(ValueError):
        PoseCNN("resnet")


def test_control_mlp_layout_and_size():
    model = ControlMLP()
    linears = [m for m in model.net if isinstance(m, torch.nn.Linear)]
    assert [(m.in_features, m.out_features) for m in linears] == [(5, 256), (256, 1024), (1024, 256), (256, 2)]
    kinds = [type(m).__name__ for m in model.net]
    assert kinds == ["Linear", "BatchNorm1d", "ReLU"] * 3 + ["Linear"]
    assert count_parameters(model) == 530_690
    model.eval()
    assert model(torch.rand(1, 3), torch.rand(1, 2)).shape == (1, 2)


def test_normalisation_is_imagenet_and_stored_in_the_state_dict():
    model = PoseCNN("compact").eval()
    assert torch.allclose(model.image_mean.flatten(), torch.tensor(IMAGENET_MEAN))
    assert torch.allclose(model.image_std.flatten(), torch.tensor(IMAGENET_STD))
    img = torch.full((1, 128, 128, 3), 255, dtype=torch.uint8)
    pre = model.preprocess(img)
    assert torch.allclose(pre[0, :, 0, 0], (1 - torch.tensor(IMAGENET_MEAN)) / torch.tensor(IMAGENET_STD))
    model.set_normalization([5.0, 6.0], [2.0, 3.0], [12.0, 0.0, 0.0], [4.0, 1.5, 0.1])
    speeds = torch.tensor([[7.0, 9.0]])
    z = model.forward_standardized(img, speeds)
    assert torch.allclose(model(img, speeds), z * torch.tensor([4.0, 1.5, 0.1]) + torch.tensor([12.0, 0.0, 0.0]))
    clone = build_model(model.config())
    clone.load_state_dict(model.state_dict())
    clone.eval()
    assert torch.equal(clone(img, speeds), model(img, speeds))
    assert model.normalization()["target"]["mean"] == [12.0, 0.0, 0.0]


# -------------------------------------------------------------------------------------- dataset


def _arrays(n, episode=0, seed=0):
    rng = np.random.default_rng(seed)
    return {"image": rng.integers(0, 256, (n, 128, 128, 3), dtype=np.uint8),
            "speeds": rng.random((n, 2), dtype=np.float32), "pose": rng.random((n, 3), dtype=np.float32),
            "control": rng.random((n, 2), dtype=np.float32), "episode": np.full(n, episode, np.int32),
            "frame": np.arange(n, dtype=np.int32), "identity": np.arange(n) % 2 == 0}


def test_shards_round_trip_atomically_and_byte_identically(tmp_path):
    arrays = _arrays(5)
    p1 = D.write_shard(tmp_path / "a.npz", **arrays)
    p2 = D.write_shard(tmp_path / "b", **arrays)
    assert p2.name == "b.npz"
    assert p1.read_bytes() == p2.read_bytes()
    assert sorted(x.name for x in tmp_path.iterdir()) == ["a.npz", "b.npz"]  # no temporary files left
    back = D.read_shard(p1)
    for k, v in arrays.items():
        assert back[k].dtype == v.dtype and np.array_equal(back[k], v)
    assert set(D.read_shard(p1, keys=["pose"])) == {"pose"}
    assert D.validate_augmented(back) == 5
    with pytest.raises(D.DatasetError) as exc:
        D.read_shard(p1, keys=["depth"])
    _one_line_error(exc, "a.npz", "depth")
    (tmp_path / "bad.npz").write_bytes(b"PK\x03\x04 not really a zip")
    with pytest.raises(D.DatasetError) as exc:
        D.read_shard(tmp_path / "bad.npz")
    _one_line_error(exc, "bad.npz")
    bad = dict(arrays, pose=arrays["pose"].astype(np.float64))
    with pytest.raises(D.DatasetError):
        D.validate_augmented(bad)


def test_manifest_round_trip_and_errors(tmp_path):
    folder = tmp_path / "ds"
    m = D.Manifest(kind="cosim-augmented", extra={"label_source": "mpc", "config": {"views": 22}})
    for ep in (3, 7):
        rel = f"shards/ep{ep}.npz"
        D.write_shard(folder / rel, **_arrays(4, episode=ep, seed=ep))
        m.add_shard(rel, 4, [ep])
        m.add_episode(ep, "roundabout", "roundabout", seed=ep, frames=4)
    m.write(folder)
    back = D.read_manifest(folder)
    assert back.kind == "cosim-augmented" and back.n == 8 and back.extra["label_source"] == "mpc"
    assert back.shards == m.shards and back.episodes == m.episodes
    data = json.loads((folder / "manifest.json").read_text())
    assert data["format_version"] == 1 and data["config"] == {"views": 22}
    sha = D.manifest_sha256(folder)
    assert len(sha) == 64 and sha == D.manifest_sha256(folder)
    arrays = D.load_arrays(folder)
    assert arrays["image"].shape == (8, 128, 128, 3) and arrays["image"].dtype == np.uint8
    assert list(np.unique(arrays["episode"])) == [3, 7]
    assert len(D.load_arrays(folder, keys=["pose", "episode"], identity_only=True)["pose"]) == 4

    with pytest.raises(D.DatasetError) as exc:
        D.read_manifest(tmp_path / "nope")
    _one_line_error(exc, "nope")
    (tmp_path / "empty").mkdir()
    with pytest.raises(D.DatasetError) as exc:
        D.read_manifest(tmp_path / "empty")
    _one_line_error(exc, "empty", "manifest.json")
    (tmp_path / "empty" / "manifest.json").write_text("{ not json")
    with pytest.raises(D.DatasetError) as exc:
        D.read_manifest(tmp_path / "empty")
    _one_line_error(exc, "manifest.json")
    (tmp_path / "empty" / "manifest.json").write_text(json.dumps(dict(data, format_version=9)))
    with pytest.raises(D.DatasetError) as exc:
        D.read_manifest(tmp_path / "empty")
    _one_line_error(exc, "format_version")
    with pytest.raises(D.DatasetError):
        D.Manifest(kind="something")


def test_collected_shards_without_identity_load_as_on_trajectory(tmp_path):
    arrays = _arrays(3)
    del arrays["identity"], arrays["image"]
    D.write_shard(tmp_path / "shards" / "a.npz", **arrays)
    m = D.Manifest(kind="cosim-collected")
    m.add_shard("shards/a.npz", 3, [0])
    m.write(tmp_path)
    out = D.load_arrays(tmp_path, keys=["pose", "episode", "identity"])
    assert out["identity"].all() and len(out["pose"]) == 3


def test_split_by_episode_never_shares_an_episode_and_is_deterministic():
    rng = np.random.default_rng(0)
    ids = np.repeat(np.arange(20), rng.integers(5, 40, 20))
    rng.shuffle(ids)
    tr, va = D.split_by_episode(ids, 0.15, seed=3)
    assert not set(ids[tr]) & set(ids[va])
    assert sorted(np.concatenate([tr, va]).tolist()) == list(range(len(ids)))
    assert 0.15 <= len(va) / len(ids) < 0.4
    tr2, va2 = D.split_by_episode(ids, 0.15, seed=3)
    assert np.array_equal(tr, tr2) and np.array_equal(va, va2)
    assert any(not np.array_equal(va, D.split_by_episode(ids, 0.15, seed=s)[1]) for s in range(4, 9))
    tr0, va0 = D.split_by_episode(ids, 0.0, seed=3)
    assert len(va0) == 0 and len(tr0) == len(ids)
    tr_big, va_big = D.split_by_episode(np.repeat([1, 2], 10), 0.9, seed=0)
    assert len(tr_big) == 10 and len(va_big) == 10  # never all episodes in validation
    with pytest.raises(D.DatasetError):
        D.split_by_episode(np.zeros(10, int), 0.15)


def test_pose_frame_helpers_invert_each_other():
    ego = (10.0, -4.0, 2.5)
    for target in [(14.0, -1.0, 2.7), (3.0, 2.0, -3.0), (10.0, 6.0, 0.0)]:
        x, y, yaw = D.target_pose_in_ego(*ego, *target)
        wx, wy, wyaw = D.pose_in_world(*ego, x, y, yaw)
        assert wx == pytest.approx(target[0]) and wy == pytest.approx(target[1])
        assert math.cos(wyaw - target[2]) == pytest.approx(1.0)
    # straight ahead / to the left in the ego frame
    assert D.target_pose_in_ego(0, 0, math.pi / 2, 0, 5, math.pi / 2) == pytest.approx((5, 0, 0))
    assert D.target_pose_in_ego(0, 0, 0, 0, 5, 0) == pytest.approx((0, 5, 0))


def test_torch_dataset_batches_through_a_seeded_dataloader():
    from torch.utils.data import BatchSampler, DataLoader, RandomSampler

    ds = D.PursuitDataset(_arrays(10)).subset(np.arange(2, 10))
    assert len(ds) == 8 and int(ds[0]["frame"]) == 2
    gen = torch.Generator().manual_seed(1)
    batches = list(BatchSampler(RandomSampler(ds, generator=gen), 3, drop_last=False))
    loader = DataLoader(ds, batch_sampler=batches, collate_fn=D.collate_batch, num_workers=0)
    seen = []
    for batch in loader:
        assert batch["image"].dtype == torch.uint8 and batch["image"].shape[1:] == (128, 128, 3)
        seen += batch["frame"].tolist()
    assert sorted(seen) == list(range(2, 10))


# --------------------------------------------------------------------------------------- policy


class _StubPose(torch.nn.Module):
    kind = "pose"
    image_size = 128
    backbone = "stub"

    def __init__(self, pose):
        super().__init__()
        self.pose = torch.tensor([pose], dtype=torch.float32)
        self.calls = []

    def forward(self, image, speeds):
        self.calls.append(speeds.clone())
        return self.pose.clone()


class _StubControl(torch.nn.Module):
    kind = "control"

    def __init__(self, out):
        super().__init__()
        self.out = torch.tensor([out], dtype=torch.float32)

    def forward(self, pose, speeds):
        return self.out.clone()


def _obs(target=True, image=True):
    ego = EgoState(x=100.0, y=50.0, yaw=math.pi / 2, v=6.0)
    tgt = VehicleState(id="t0", x=100.0, y=62.0, yaw=math.pi / 2 + 0.1, v=7.5, length_m=4.7, width_m=1.9,
                       role="target", lane_id="E0_0") if target else None
    images = {"policy": np.random.default_rng(0).integers(0, 256, (128, 128, 3), dtype=np.uint8)} if image else {}
    return Observation(frame=3, time_s=0.3, ego=ego, target_estimate=tgt, images=images)


def test_policy_controller_gives_bounded_controls_from_an_observation():
    ctrl = PolicyController(PoseCNN("compact"), ControlMLP(), throttle_bounds=(0.0, 1.0), num_threads=None)
    for obs in (_obs(), _obs(target=False)):
        u = ctrl.act(obs)
        assert isinstance(u, Control)
        assert 0.0 <= u.throttle <= 1.0 and -1.0 <= u.steer <= 1.0
        info = ctrl.info()
        assert {"pose_x_m", "pose_y_m", "pose_yaw_rad", "infer_ms"} <= set(info)
        assert all(isinstance(v, float) for v in info.values())
    ctrl.reset()
    assert ctrl.info() == {}
    clipped = PolicyController(PoseCNN("compact"), _StubControl([5.0, -7.0]), throttle_bounds=(-1.0, 1.0),
                               steer_bounds=(-0.5, 0.5), num_threads=None)
    assert clipped.act(_obs()) == Control(throttle=1.0, steer=-0.5)
    nan = PolicyController(PoseCNN("compact"), _StubControl([float("nan"), float("nan")]), num_threads=None)
    assert nan.act(_obs()) == Control(throttle=0.0, steer=0.0)


def test_policy_controller_feeds_v_ref_and_v_ego_and_rejects_a_missing_image():
    pose = _StubPose([12.0, 0.0, 0.1])
    ctrl = PolicyController(pose, ControlMLP(), num_threads=None)
    ctrl.act(_obs())
    assert pose.calls[-1].tolist() == [[7.5, 6.0]]
    ctrl.act(_obs(target=False))  # the last known target speed
    assert pose.calls[-1].tolist() == [[7.5, 6.0]]
    with pytest.raises(UserError) as exc:
        ctrl.act(_obs(image=False))
    _one_line_error(exc, "policy")
    bad = _obs()
    bad = Observation(frame=0, time_s=0, ego=bad.ego, target_estimate=bad.target_estimate,
                      images={"policy": np.zeros((64, 64, 3), np.uint8)})
    with pytest.raises(UserError):
        ctrl.act(bad)


class _RecordingControl(_StubControl):
    def __init__(self, out):
        super().__init__(out)
        self.poses = []

    def forward(self, pose, speeds):
        self.poses.append(pose.clone())
        return self.out.clone()


def test_policy_controller_with_a_track_gives_the_mlp_the_held_pose_after_a_jump():
    from cosim.learning.pose_track import PoseTrack

    pose, control = _StubPose([12.0, 0.0, 0.0]), _RecordingControl([0.3, 0.0])
    ctrl = PolicyController(pose, control, num_threads=None, track=PoseTrack(gate_m=3.0))
    base = _obs()
    still = EgoState(x=0.0, y=0.0, yaw=0.0, v=0.0)

    def at(t):
        return Observation(frame=int(round(t * 10)), time_s=t, ego=still, target_estimate=None, images=base.images)

    ctrl.act(at(0.0))
    pose.pose = torch.tensor([[12.0, -6.0, 0.0]])  # the CNN's pose jumps 6 m sideways
    ctrl.act(at(0.1))
    # the target's speed is unknown: the ego's own (0) is the fallback, so the held pose stands still
    assert control.poses[-1].flatten().tolist() == pytest.approx([12.0, 0.0, 0.0])
    info = ctrl.info()
    assert info["track_measured"] == 0.0 and info["pose_y_m"] == pytest.approx(0.0)
    ctrl.reset()  # a new episode: the track starts from the first pose again
    ctrl.act(at(0.0))
    assert control.poses[-1].flatten().tolist() == pytest.approx([12.0, -6.0, 0.0])
    assert ctrl.info()["track_measured"] == 1.0


def test_control_only_controller_uses_the_ground_truth_relative_pose():
    ctrl = ControlOnlyController(_StubControl([0.3, 0.2]), num_threads=None)
    assert ctrl.act(_obs()) == Control(throttle=pytest.approx(0.3), steer=pytest.approx(0.2))
    info = ctrl.info()
    assert info["pose_x_m"] == pytest.approx(12.0) and info["pose_y_m"] == pytest.approx(0.0, abs=1e-9)
    assert info["pose_yaw_rad"] == pytest.approx(0.1)
    assert ctrl.act(_obs(target=False)) == Control(throttle=0.0, steer=0.0)


def test_pose_cnn_perception_returns_the_target_in_world_coordinates():
    perception = PoseCNNPerception(_StubPose([10.0, 2.0, 0.2]), num_threads=None)
    obs = _obs()
    target = obs.target_estimate
    ego_vs = VehicleState(id="ego", x=obs.ego.x, y=obs.ego.y, yaw=obs.ego.yaw, v=obs.ego.v, length_m=4.7,
                          width_m=1.9, role="ego")
    world = WorldSnapshot(frame=3, time_s=0.3, ego=ego_vs, target=target)
    out = perception.observe(world, obs.ego, obs.images)
    est = out.target_estimate
    # ego at (100, 50) facing +y: 10 m ahead is +y, 2 m to the left is -x
    assert (est.x, est.y) == (pytest.approx(98.0), pytest.approx(60.0))
    assert est.yaw == pytest.approx(math.pi / 2 + 0.2)
    assert est.v == target.v and est.length_m == target.length_m and est.lane_id == ""
    assert out.images is obs.images and out.ego == obs.ego
    info = perception.info()
    assert info["pose_err_x_m"] == pytest.approx(-2.0) and info["pose_err_y_m"] == pytest.approx(2.0)
    none = perception.observe(WorldSnapshot(frame=3, time_s=0.3, ego=ego_vs, target=None), obs.ego, obs.images)
    assert none.target_estimate is None


def test_bench_policy_inference_reports_both_backbones():
    out = bench_policy_inference(frames=10, warmup=2)
    for bb in ("compact", "alexnet"):
        assert out[bb]["act_ms_median"] > 0 and out[bb]["fps"] > 0
        assert out[bb]["cnn_ms_median"] <= out[bb]["act_ms_median"] + 1e-6
    assert out["gaze_view_ms_median"] > 0


class _FeaturePose(_StubPose):
    """A stub PoseCNN with the feature split the visibility head uses."""

    def pooled_features(self, image):
        return torch.zeros((image.shape[0], 4))

    def pose_from_features(self, features, speeds):
        self.calls.append(speeds.clone())
        return self.pose.clone()


class _ConstVisibility(torch.nn.Module):
    """Gives the logits in turn (the last one from then on)."""

    kind = "visibility"

    def __init__(self, *logits):
        super().__init__()
        self.logits = [float(v) for v in logits]

    def forward(self, features):
        logit = self.logits.pop(0) if len(self.logits) > 1 else self.logits[0]
        return torch.full((features.shape[0],), logit)


def test_a_pose_the_visibility_head_rejects_is_held_by_the_track():
    from cosim.learning.pose_track import PoseTrack

    still = EgoState(x=0.0, y=0.0, yaw=0.0, v=0.0)
    base = _obs()

    def at(t):
        return Observation(frame=int(round(t * 10)), time_s=t, ego=still, target_estimate=None, images=base.images)

    outs = {}
    for name, later in (("sure", 5.0), ("never", -5.0)):  # the first pose is seen either way
        pose, control = _FeaturePose([12.0, 0.0, 0.0]), _RecordingControl([0.3, 0.0])
        ctrl = PolicyController(pose, control, num_threads=None, track=PoseTrack(),
                                visibility=_ConstVisibility(5.0, later))
        ctrl.act(at(0.0))
        pose.pose = torch.tensor([[12.0, 1.0, 0.0]])  # within the gate: kept when it counts as seen
        ctrl.act(at(0.1))
        outs[name] = (control.poses[-1].flatten().tolist(), ctrl.info())
    assert outs["sure"][0] == pytest.approx([12.0, 1.0, 0.0]) and outs["sure"][1]["track_measured"] == 1.0
    assert outs["never"][0] == pytest.approx([12.0, 0.0, 0.0]) and outs["never"][1]["track_measured"] == 0.0
    assert outs["sure"][1]["visibility_p"] == pytest.approx(1 / (1 + math.exp(-5.0)))
    with pytest.raises(ScenarioError, match="needs controller.policy.track"):
        PolicyController(_FeaturePose([1.0, 0.0, 0.0]), _RecordingControl([0.0, 0.0]), num_threads=None,
                         visibility=_ConstVisibility(0.0))


class _ImagePose(_StubPose):
    """A stub PoseCNN that keeps the images it is given."""

    def forward(self, image, speeds):
        self.images = getattr(self, "images", []) + [image[0].numpy().copy()]
        return super().forward(image, speeds)


def test_the_gaze_turns_the_crop_towards_the_last_bearing_and_relabels_its_pose_back():
    from cosim.learning.augment import gaze_offset, relabel, rotated_crop
    from cosim.learning.policy import Gaze
    from cosim.render.camera import crop_resize
    from cosim.scenario import CameraConfig

    camera = CameraConfig(enabled=True, views=("policy", "main"))
    gaze = Gaze(camera, max_deg=30.0, deadband_deg=15.0)
    # dead ahead and inside the deadband: the centre crop; past it by d: turned by d, at most 30 deg
    assert [round(math.degrees(gaze.yaw_for(math.radians(b))), 9) for b in (0, 15, -20, 40, 80, -80)] == \
        [0.0, 0.0, -5.0, 25.0, 30.0, -30.0]
    assert gaze.yaw_for(float("nan")) == 0.0
    main = np.random.default_rng(1).integers(0, 256, (camera.height_px, camera.width_px, 3), dtype=np.uint8)
    policy = crop_resize(main, *camera.policy_crop_px, size_px=(128, 128))
    still = EgoState(x=0.0, y=0.0, yaw=0.0, v=0.0)
    obs = Observation(frame=0, time_s=0.0, ego=still, target_estimate=None, images={"policy": policy, "main": main})
    truth = np.array([6.0, 8.0, 0.4])  # bearing 53.13 deg: the gaze turns by 30 deg
    pose, control = _ImagePose(truth.tolist()), _RecordingControl([0.3, 0.0])
    ctrl = PolicyController(pose, control, num_threads=None, gaze=gaze)
    ctrl.act(obs)  # no bearing yet: the centre crop, the pose as it is
    assert (pose.images[0] == policy).all() and ctrl.info()["gaze_deg"] == 0.0
    offset = gaze_offset(gaze.mount, math.radians(30.0))
    pose.pose = torch.tensor(relabel(truth, offset)[None], dtype=torch.float32)  # what a right CNN sees turned
    ctrl.act(obs)
    assert ctrl.info()["gaze_deg"] == pytest.approx(30.0)
    assert (pose.images[1] == rotated_crop(main, gaze.intrinsics, gaze.mount, math.radians(30.0),
                                           camera.policy_crop_px, (128, 128))[0]).all()
    assert control.poses[-1].flatten().tolist() == pytest.approx(truth.tolist(), abs=1e-5)
    ctrl.reset()
    ctrl.act(obs)
    assert ctrl.info()["gaze_deg"] == 0.0
    with pytest.raises(UserError, match="'main' camera image"):
        ctrl.act(Observation(frame=1, time_s=0.1, ego=still, target_estimate=None, images={"policy": policy}))
    with pytest.raises(ScenarioError, match="needs the camera"):
        Gaze(None, 30.0)
    with pytest.raises(ScenarioError, match=r"gaze_max_deg: 44 turns .* past 90° .* at most 43"):
        Gaze(camera, 44.0)  # its crop's far rays would point behind the main camera


def test_the_gaze_turns_the_tracks_field_of_view():
    """A standing target at 53 deg, outside the centre crop's ±47: only with the crop turned towards it
    does the track keep the PoseCNN's (slightly different) pose."""
    from cosim.learning.augment import gaze_offset, relabel
    from cosim.learning.policy import Gaze
    from cosim.learning.pose_track import PoseTrack
    from cosim.scenario import CameraConfig

    camera = CameraConfig(enabled=True, views=("policy", "main"))
    main = np.zeros((camera.height_px, camera.width_px, 3), np.uint8)
    policy = np.zeros((128, 128, 3), np.uint8)
    still = EgoState(x=0.0, y=0.0, yaw=0.0, v=0.0)
    truth, moved = np.array([6.0, 8.0, 0.4]), np.array([6.5, 8.5, 0.4])
    kept = {}
    for max_deg in (30.0, None):
        gaze = Gaze(camera, max_deg) if max_deg else None
        pose, control = _ImagePose(truth.tolist()), _RecordingControl([0.0, 0.0])
        ctrl = PolicyController(pose, control, num_threads=None, gaze=gaze, track=PoseTrack(fov_deg=47.0))
        for k in range(2):
            obs = Observation(frame=k, time_s=0.1 * k, ego=still, target_estimate=None,
                              images={"policy": policy, "main": main})
            ctrl.act(obs)
            # the pose the CNN gives next, in the frame of the view it will see
            offset = gaze_offset(gaze.mount, math.radians(30.0)) if gaze else np.zeros(3)
            pose.pose = torch.tensor(relabel(moved, offset)[None], dtype=torch.float32)
        kept[max_deg] = (ctrl.info()["track_measured"], control.poses[-1].flatten().tolist())
    assert kept[30.0][0] == 1.0 and kept[30.0][1] == pytest.approx(moved.tolist(), abs=1e-5)
    assert kept[None][0] == 0.0 and kept[None][1] == pytest.approx(truth.tolist(), abs=1e-5)


def test_the_gaze_is_checked_in_the_scenario():
    from cosim.scenario import scenario_from_dict

    policy = {"type": "policy", "policy": {"pose": "p.pt", "control": "c.pt", "gaze_max_deg": 30}}
    base = {"name": "x", "network": "roundabout", "controller": policy,
            "sensors": {"camera": {"enabled": True, "views": ["policy", "main"]}}}
    assert scenario_from_dict(base).controller.params.gaze_max_deg == 30.0
    with pytest.raises(ScenarioError, match=r"list 'main' in sensors\.camera\.views"):
        scenario_from_dict({**base, "sensors": {"camera": {"enabled": True, "views": ["policy"]}}})
    with pytest.raises(ScenarioError, match=r"controller\.policy\.gaze_max_deg: must be in \[0, 90\]"):
        scenario_from_dict({**base, "controller": {**policy, "policy": {**policy["policy"], "gaze_max_deg": 91}}})
    with pytest.raises(ScenarioError, match=r"controller\.policy\.gaze_max_deg: needs policy\.pose"):
        scenario_from_dict({**base, "controller": {**policy, "policy": {"control": "c.pt", "gaze_max_deg": 30}}})
