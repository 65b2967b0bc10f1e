"""The paper's two networks (Sec. III-C), as released, trained from scratch here.

    PoseCNN(backbone="alexnet" | "compact")    image (N,H,W,3) uint8 RGB + speeds (N,2) m/s -> pose (N,3)
    ControlMLP()                               pose (N,3) + speeds (N,2) -> control (N,2) = (throttle, steer)

Both modules work in physical units at their boundary: they hold their input and output normalisation
as buffers (saved in the state dict, so a checkpoint is self-contained):

- images: uint8 RGB -> float in [0, 1] -> ImageNet mean/std (as released);
- speeds (v_ref, v_ego), the MLP's pose input: standardised with the training set's mean/std;
- outputs (pose x, y, yaw or throttle, steer): the network predicts standardised values, which
  `forward` maps back with the training set's mean/std. `forward_standardized` returns them raw, for
  the loss.

With identity statistics (the defaults before `set_normalization`) the modules are the released
networks exactly. docs/learning.md has the parameter counts and the measured inference times.
"""

from __future__ import annotations

from typing import Sequence

import torch
from torch import nn

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
IMAGE_SIZE = 128
BACKBONES = ("alexnet", "compact")
POSE_NAMES = ("x_m", "y_m", "yaw_rad")
CONTROL_NAMES = ("throttle", "steer")
SPEED_NAMES = ("v_ref_mps", "v_ego_mps")


def alexnet_features() -> nn.Sequential:
    """The layer shapes of torchvision's AlexNet `features` (written out: torchvision is not installed)."""
    return nn.Sequential(
        nn.Conv2d(3, 64, kernel_size=11, stride=4, padding=2), nn.ReLU(inplace=True),
        nn.MaxPool2d(kernel_size=3, stride=2),
        nn.Conv2d(64, 192, kernel_size=5, padding=2), nn.ReLU(inplace=True),
        nn.MaxPool2d(kernel_size=3, stride=2),
        nn.Conv2d(192, 384, kernel_size=3, padding=1), nn.ReLU(inplace=True),
        nn.Conv2d(384, 256, kernel_size=3, padding=1), nn.ReLU(inplace=True),
        nn.Conv2d(256, 256, kernel_size=3, padding=1), nn.ReLU(inplace=True),
        nn.MaxPool2d(kernel_size=3, stride=2),
    )


def _conv_bn(c_in: int, c_out: int, k: int, stride: int) -> list[nn.Module]:
    return [nn.Conv2d(c_in, c_out, k, stride=stride, padding=k // 2, bias=False), nn.BatchNorm2d(c_out),
            nn.ReLU(inplace=True)]


def compact_features() -> nn.Sequential:
    """A small strided CNN for CPU presets: 128 px -> 8x8x256, 0.36 M parameters.

    Like AlexNet it starts with a large stride-4 kernel; BatchNorm makes it train from scratch at lr 1e-3.
    """
    return nn.Sequential(
        *_conv_bn(3, 48, 7, 4),     # 32 x 32
        *_conv_bn(48, 96, 3, 2),    # 16 x 16
        *_conv_bn(96, 96, 3, 1),
        *_conv_bn(96, 192, 3, 2),   # 8 x 8
        *_conv_bn(192, 256, 1, 1),
    )


class _Standardizer(nn.Module):
    """y = (x - mean) / std with the statistics as buffers; `inverse` maps back."""

    def __init__(self, n: int):
        super().__init__()
        self.register_buffer("mean", torch.zeros(n))
        self.register_buffer("std", torch.ones(n))

    def set(self, mean: Sequence[float], std: Sequence[float]) -> None:
        mean_t = torch.as_tensor(mean, dtype=torch.float32).reshape(self.mean.shape)
        std_t = torch.as_tensor(std, dtype=torch.float32).reshape(self.std.shape).clamp_min(1e-6)
        self.mean.copy_(mean_t)
        self.std.copy_(std_t)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return (x - self.mean) / self.std

    def inverse(self, z: torch.Tensor) -> torch.Tensor:
        return z * self.std + self.mean

    def stats(self) -> dict[str, list[float]]:
        return {"mean": [float(v) for v in self.mean], "std": [float(v) for v in self.std]}


class PoseCNN(nn.Module):
    """Image + (v_ref, v_ego) -> target pose (x m, y m, yaw rad) in the ego frame (x forward, y left).

    features -> adaptive max-pool to 256 -> concat speeds (258) -> Linear(64) -> ReLU -> Linear(3).
    """

    kind = "pose"

    def __init__(self, backbone: str = "alexnet", image_size: int = IMAGE_SIZE):
        super().__init__()
        if backbone not in BACKBONES:
            raise ValueError(f"backbone must be one of {BACKBONES}, got {backbone!r}")
        self.backbone = backbone
        self.image_size = int(image_size)
        self.features = alexnet_features() if backbone == "alexnet" else compact_features()
        self.pool = nn.AdaptiveMaxPool2d(1)
        self.head = nn.Sequential(nn.Linear(256 + 2, 64), nn.ReLU(inplace=True), nn.Linear(64, 3))
        self.register_buffer("image_mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1))
        self.register_buffer("image_std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1))
        self.speed_norm = _Standardizer(2)
        self.target_norm = _Standardizer(3)

    def config(self) -> dict:
        return {"class": "PoseCNN", "backbone": self.backbone, "image_size": self.image_size}

    def set_normalization(self, speeds_mean, speeds_std, target_mean, target_std) -> None:
        self.speed_norm.set(speeds_mean, speeds_std)
        self.target_norm.set(target_mean, target_std)

    def normalization(self) -> dict:
        return {"image_mean": list(IMAGENET_MEAN), "image_std": list(IMAGENET_STD), "image_scale": 1.0 / 255.0,
                "speeds": self.speed_norm.stats(), "target": self.target_norm.stats(),
                "speeds_names": list(SPEED_NAMES), "target_names": list(POSE_NAMES)}

    def preprocess(self, image: torch.Tensor) -> torch.Tensor:
        """(N,H,W,3) uint8 RGB -> (N,3,H,W) float, ImageNet-normalised, channels-last in memory."""
        x = image.permute(0, 3, 1, 2).float().div_(255.0)
        return ((x - self.image_mean) / self.image_std).contiguous(memory_format=torch.channels_last)

    def pooled_features(self, image: torch.Tensor) -> torch.Tensor:
        """(N,H,W,3) uint8 -> (N,256): what the head sees of the image (also the VisibilityHead's input)."""
        return self.pool(self.features(self.preprocess(image))).flatten(1)

    def forward_standardized(self, image: torch.Tensor, speeds: torch.Tensor) -> torch.Tensor:
        return self.head_standardized(self.pooled_features(image), speeds)

    def head_standardized(self, features: torch.Tensor, speeds: torch.Tensor) -> torch.Tensor:
        return self.head(torch.cat([features, self.speed_norm(speeds)], dim=1))

    def forward(self, image: torch.Tensor, speeds: torch.Tensor) -> torch.Tensor:
        return self.pose_from_features(self.pooled_features(image), speeds)

    def pose_from_features(self, features: torch.Tensor, speeds: torch.Tensor) -> torch.Tensor:
        pose = self.target_norm.inverse(self.head_standardized(features, speeds))
        yaw = pose[:, 2]
        # a heading: reported in [-pi, pi) (a model trained with wrap_yaw may go beyond); untouched inside
        return torch.cat([pose[:, :2], torch.where(yaw.abs() < torch.pi, yaw, wrap_angle(yaw))[:, None]], dim=1)


class VisibilityHead(nn.Module):
    """A PoseCNN's pooled features (256) -> logit of "the target is in the image" (not in the paper).

    Standardised features -> Linear(1), trained on a frozen PoseCNN (learning/visibility.py); it is
    tied to that PoseCNN by the sha256 of its checkpoint file (`pose_sha256`)."""

    kind = "visibility"

    def __init__(self, pose_sha256: str = "", n_features: int = 256):
        super().__init__()
        self.pose_sha256 = str(pose_sha256)
        self.n_features = int(n_features)
        self.feature_norm = _Standardizer(self.n_features)
        self.linear = nn.Linear(self.n_features, 1)

    def config(self) -> dict:
        return {"class": "VisibilityHead", "pose_sha256": self.pose_sha256, "n_features": self.n_features}

    def forward(self, features: torch.Tensor) -> torch.Tensor:
        """(N,256) -> (N,) logits; sigmoid gives p(visible)."""
        return self.linear(self.feature_norm(features))[:, 0]


class ControlMLP(nn.Module):
    """(pose x, y, yaw, v_ref, v_ego) -> (throttle, steer): 5 -> 256 -> 1024 -> 256 (Linear+BN+ReLU) -> 2."""

    kind = "control"

    def __init__(self, hidden: Sequence[int] = (256, 1024, 256)):
        super().__init__()
        self.hidden = tuple(int(h) for h in hidden)
        layers: list[nn.Module] = []
        width = 5
        for h in self.hidden:
            layers += [nn.Linear(width, h), nn.BatchNorm1d(h), nn.ReLU(inplace=True)]
            width = h
        layers.append(nn.Linear(width, 2))
        self.net = nn.Sequential(*layers)
        self.input_norm = _Standardizer(5)
        self.target_norm = _Standardizer(2)

    def config(self) -> dict:
        return {"class": "ControlMLP", "hidden": list(self.hidden)}

    def set_normalization(self, input_mean, input_std, target_mean, target_std) -> None:
        self.input_norm.set(input_mean, input_std)
        self.target_norm.set(target_mean, target_std)

    def normalization(self) -> dict:
        return {"inputs": self.input_norm.stats(), "target": self.target_norm.stats(),
                "inputs_names": list(POSE_NAMES + SPEED_NAMES), "target_names": list(CONTROL_NAMES)}

    def forward_standardized(self, pose: torch.Tensor, speeds: torch.Tensor) -> torch.Tensor:
        return self.net(self.input_norm(torch.cat([pose, speeds], dim=1)))

    def forward(self, pose: torch.Tensor, speeds: torch.Tensor) -> torch.Tensor:
        return self.target_norm.inverse(self.forward_standardized(pose, speeds))


def wrap_angle(angle: torch.Tensor) -> torch.Tensor:
    """Angles in rad mapped into [-pi, pi)."""
    return torch.remainder(angle + torch.pi, 2.0 * torch.pi) - torch.pi


def build_model(config: dict) -> nn.Module:
    """A module from its `config()` dict (as stored in a checkpoint)."""
    cls = config.get("class")
    if cls == "PoseCNN":
        return PoseCNN(backbone=config.get("backbone", "alexnet"), image_size=int(config.get("image_size", IMAGE_SIZE)))
    if cls == "ControlMLP":
        return ControlMLP(hidden=tuple(config.get("hidden", (256, 1024, 256))))
    if cls == "VisibilityHead":
        return VisibilityHead(pose_sha256=config.get("pose_sha256", ""), n_features=int(config.get("n_features", 256)))
    raise ValueError(f"unknown model class {cls!r}")


def count_parameters(module: nn.Module) -> int:
    return sum(p.numel() for p in module.parameters())
