"""The readers of a run directory's files (CSV tables and their '# step=..' first lines, JSON,
TOML, one-number files, scene files, config.toml's '# scene: ' line) and of lengths, each raising
RunError with a one-line message naming the path."""

import json
import os
import re
import tomllib

import numpy as np


class RunError(Exception):
    """A bad input: the message names the path."""


def parse_length_m(value, where):
    """'0.00135m', '45um', '4.5mm' or a bare number of millimetres (as scene configs read
    it) -> metres."""
    if isinstance(value, (int, float)):
        return float(value) * 1e-3
    m = re.fullmatch(r"\s*([-+0-9.eE]+)\s*(m|cm|mm|um|µm)?\s*", str(value))
    if not m:
        raise RunError(f"{where}: '{value}' is not a length")
    scale = {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6, "µm": 1e-6, None: 1e-3}[m.group(2)]
    try:
        return float(m.group(1)) * scale
    except ValueError:
        raise RunError(f"{where}: '{value}' is not a length") from None


def parse_header_comment(line, path, keys):
    """'# step=1 t_norm=0.16 x=..' -> {key: float} for the keys asked for."""
    if not line.startswith("#"):
        raise RunError(f"'{path}': first line is not '# step=.. t_norm=..'")
    fields = dict(re.findall(r"(\w+)=(\S+)", line))
    out = {}
    for k in keys:
        if k not in fields:
            raise RunError(f"'{path}': first line lacks {k}=")
        try:
            out[k] = float(fields[k])
        except ValueError:
            raise RunError(f"'{path}': {k}={fields[k]} is not a number") from None
    return out


def read_text(path, kind):
    """The text of a UTF-8 file; RunError naming the path if it cannot be read or is not
    `kind` (for the message: "a text CSV")."""
    try:
        with open(path, "r", encoding="utf-8") as f:
            return f.read()
    except OSError as e:
        raise RunError(f"cannot read '{path}': {e.strerror}") from None
    except UnicodeDecodeError:
        raise RunError(f"'{path}' is not {kind}") from None


def read_csv_table(path, columns, skip_lines=0):
    """Reads a numeric CSV whose header (after skip_lines lines) names `columns` (first
    column may be text when columns[0] starts with '@'). Returns (header_lines, rows)."""
    lines = read_text(path, "a text CSV").splitlines()
    if len(lines) < skip_lines + 1:
        raise RunError(f"'{path}' is empty or truncated")
    head = lines[:skip_lines]
    header = [c.strip() for c in lines[skip_lines].split(",")]
    names = [c.lstrip("@") for c in columns]
    if header != names:
        raise RunError(f"'{path}': header is '{lines[skip_lines]}', expected '{','.join(names)}'")
    rows = []
    for n, line in enumerate(lines[skip_lines + 1:], start=skip_lines + 2):
        if not line.strip():
            continue
        cells = line.split(",")
        if len(cells) != len(columns):
            raise RunError(f"'{path}': line {n} has {len(cells)} fields, expected {len(columns)}")
        row = []
        for c, spec in zip(cells, columns):
            if spec.startswith("@"):
                row.append(c.strip())
                continue
            try:
                v = float(c)
            except ValueError:
                raise RunError(f"'{path}': line {n}: '{c}' is not a number") from None
            row.append(v)
        rows.append(row)
    return head, rows


def read_json(path):
    """A JSON object file (summary.json) as a dict."""
    try:
        with open(path, "r", encoding="utf-8") as f:
            value = json.load(f)
    except OSError as e:
        raise RunError(f"cannot read '{path}': {e.strerror}") from None
    except (ValueError, UnicodeDecodeError) as e:
        raise RunError(f"'{path}' is not valid JSON ({e})") from None
    if not isinstance(value, dict):
        raise RunError(f"'{path}' is not a JSON object")
    return value


def read_toml(path):
    """A TOML file (config.toml, a scene config) as a dict."""
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except OSError as e:
        raise RunError(f"cannot read '{path}': {e.strerror}") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise RunError(f"'{path}' is not valid TOML ({e})") from None


def read_number_file(path):
    """A file holding one number (a study's RUN.seconds, LIGGGHTS' wall_seconds: the last word)."""
    words = read_text(path, "a text file").split()
    try:
        return float(words[-1])
    except (IndexError, ValueError):
        raise RunError(f"'{path}' does not end in a number") from None


def scene_attribute(path, name):
    """An attribute of a scene file (tpms_dem pack): 'count_wall', 'config_toml', ..."""
    try:
        import h5py
    except ImportError:
        raise RunError(f"cannot read '{path}': no h5py (use /usr/bin/python3)") from None
    if not os.path.isfile(path):
        raise RunError(f"scene file '{path}' does not exist")
    try:
        with h5py.File(path, "r") as f:
            if name not in f.attrs:
                raise RunError(f"'{path}' is not a scene file (no '{name}' attribute)")
            value = f.attrs[name]
    except RunError:
        raise
    except Exception as e:  # h5py raises OSError, KeyError, ... for a file that is not HDF5
        raise RunError(f"'{path}' is not a scene file ({e})") from None
    if isinstance(value, bytes):
        value = value.decode("utf-8")
    elif isinstance(value, np.generic):
        value = value.item()
    return value


def scene_of_config(config_toml):
    """The scene file a run was made from: its config.toml's first line, '# scene: PATH'
    (None when there is no such line)."""
    try:
        with open(config_toml, "r", encoding="utf-8") as f:
            first = f.readline().rstrip("\n")
    except (OSError, UnicodeDecodeError):
        return None
    return first[len("# scene: "):] if first.startswith("# scene: ") else None
