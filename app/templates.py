"""The shader texts the editor ships: the built-in sample and the New Shader boilerplate."""

from __future__ import annotations

import re
from importlib import resources
from pathlib import Path

DEFAULT_SAMPLE_NAME = "RainbowRipple.fx"


def default_sample_text() -> str:
    return resources.files(__package__).joinpath("default_sample.fx").read_text(encoding="utf-8")


def new_shader_text(class_name: str) -> str:
    template = resources.files(__package__).joinpath("new_shader.fx").read_text(encoding="utf-8")
    return template.replace("{class_name}", class_name)


def class_name_for(path: Path) -> str:
    """A C# class name from a file name: 'color modifier.fx' -> 'ColorModifierEffect'."""
    words = re.findall(r"[A-Za-z0-9]+", path.stem)
    name = "".join(w[:1].upper() + w[1:] for w in words) or "Custom"
    if name[0].isdigit():
        name = "Shader" + name
    return name if name.endswith("Effect") else name + "Effect"
