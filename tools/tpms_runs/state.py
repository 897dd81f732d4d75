"""The studies' skip/resume rule, run_state(): the rule of `tpms_dem sweep` (src/sweep/), for
study scripts that start `tpms_dem evacuate` one run at a time."""

import hashlib
import json
import math
import os
import re
import shutil
import tomllib

from .files import RunError, parse_length_m, read_toml, scene_attribute, scene_of_config

# The config keys each `evacuate` option sets ("protocol": the whole [protocol], whose
# canonical form resolves a vibration or a rotation from several keys and the run's end).
OPTION_KEYS = {
    "--kc": ["material.cohesion_kJ_per_m3"],
    "--coulomb-cap": ["material.coulomb_cap"],
    "--steps": ["run.steps", "protocol"],  # a vibration stops at the run's end by default
    "--output-every": ["run.output_every"],
    "--wall": ["run.wall"],
    "--checkpoint-every": ["run.checkpoint_every"],
    "--stop-at-rest": ["run.stop_at_rest"],
    "--realizations": ["run.realizations"],
    "--config": ["material", "run", "protocol"],
}
PROTOCOL_OPTIONS = ("--up", "--vibration-", "--rotation-", "--tilt")
# What an option changes no result of, left out of the comparison (as the sweep does).
UNCOMPARED_OPTIONS = ("--threads",)
UNCOMPARED_KEYS = ("run.checkpoint_every",)
REMEDY = "remove it, or choose another OUT"


def option_pairs(options):
    """['--kc', '35', '--set=run.steps=10'] -> [('--kc', '35'), ('--set', 'run.steps=10')]:
    every evacuate option a study passes takes one value."""
    pairs, i = [], 0
    while i < len(options):
        opt = options[i]
        if not opt.startswith("--"):
            raise RunError(f"evacuate option '{opt}' does not start with --")
        if "=" in opt:
            name, _, value = opt.partition("=")
            i += 1
        elif i + 1 < len(options):
            name, value = opt, options[i + 1]
            i += 2
        else:
            raise RunError(f"evacuate option '{opt}' has no value")
        if name not in UNCOMPARED_OPTIONS:
            pairs.append((name, value))
    return pairs


def touched_keys(pairs):
    """The [material]/[run]/[protocol] keys ('section.key', or a whole 'section') the options set."""
    keys = set()
    for name, value in pairs:
        if name == "--set":
            key = value.partition("=")[0].strip()
            section = key.partition(".")[0]
            keys.add("protocol" if section == "protocol" else key)
            if key in ("run.steps", "run.time_step"):
                keys.add("protocol")
        elif name in OPTION_KEYS:
            keys.update(OPTION_KEYS[name])
        elif name.startswith(PROTOCOL_OPTIONS):
            keys.add("protocol")
        else:  # an option this rule does not know: nothing of the run's physics is compared
            keys.update(("material", "run", "protocol"))
    return keys


# Options whose value is the config key's own (so config.toml can be checked against them).
DIRECT_OPTIONS = {"--kc": "material.cohesion_kJ_per_m3", "--coulomb-cap": "material.coulomb_cap",
                  "--steps": "run.steps", "--output-every": "run.output_every", "--wall": "run.wall",
                  "--stop-at-rest": "run.stop_at_rest", "--realizations": "run.realizations"}
LENGTH = re.compile(r"\s*[-+0-9.eE]+\s*(m|cm|mm|um|µm)\s*")


def intended_values(pairs):
    """{'section.key': value} of the options whose value config.toml holds as given: --kc,
    --steps, --wall, ... and --set of a [material] or [run] key (TOML, or bare text)."""
    out = {}
    for name, value in pairs:
        if name == "--set":
            key, eq, text = value.partition("=")
            key = key.strip()
            if not eq or key.partition(".")[0] not in ("material", "run"):
                continue
            try:
                out[key] = tomllib.loads(f"v = {text.strip()}")["v"]
            except tomllib.TOMLDecodeError:
                out[key] = text.strip()
        elif name in DIRECT_OPTIONS:
            if name == "--stop-at-rest":
                flag = {"true": True, "on": True, "yes": True, "1": True,
                        "false": False, "off": False, "no": False, "0": False}.get(value.strip().lower())
                if flag is not None:
                    out[DIRECT_OPTIONS[name]] = flag
            else:
                try:
                    out[DIRECT_OPTIONS[name]] = tomllib.loads(f"v = {value.strip()}")["v"]
                except tomllib.TOMLDecodeError:
                    out[DIRECT_OPTIONS[name]] = value.strip()
    return out


def _same_setting(made, given):
    """config.toml's value against an option's: numbers to 1e-12, lengths in metres (a bare
    number is millimetres, as configs read it), everything else exactly."""
    if isinstance(made, bool) or isinstance(given, bool):
        return made is given
    if isinstance(made, str) and LENGTH.fullmatch(made) and isinstance(given, (str, int, float)):
        try:
            a, b = parse_length_m(made, "x"), parse_length_m(given, "x")
        except RunError:
            return False
        return math.isclose(a, b, rel_tol=1e-12, abs_tol=0.0)
    if isinstance(made, (int, float)) and isinstance(given, (int, float)):
        return math.isclose(made, given, rel_tol=1e-12, abs_tol=1e-300)
    return made == given


def _same_value(a, b):
    if a == b:
        return True
    try:
        return float(a) == float(b)
    except ValueError:
        return False


def _sha256(path):
    try:
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()
    except OSError as e:
        raise RunError(f"cannot read '{path}': {e.strerror}") from None


def request_of(scene, pairs):
    """What a study asks of one run: the scene, the options, and the bytes of any --config."""
    return {"scene": os.path.abspath(scene), "options": [list(p) for p in pairs],
            "files": {v: _sha256(v) for n, v in pairs if n == "--config"}}


def request_path(run):
    """Where a study keeps what it asked of RUN: RUN.request.json, beside it (as the sweep keeps
    RUN.toml and RUN.log)."""
    return os.path.normpath(run) + ".request.json"


def _flat(table, prefix=""):
    out = {}
    for k, v in table.items():
        if isinstance(v, dict):
            out.update(_flat(v, f"{prefix}{k}."))
        else:
            out[prefix + k] = v
    return out


def check_made_as_asked(run, scene, pairs):
    """Refuses (RunError) a finished or stopped run that was not made from this scene with
    these settings, as the sweep does (run.checkpoint_every and --threads aside). Its
    config.toml must name the scene and be the config these options make of the scene's:
    the scene's [cell] and [bed]; the value of each option that config.toml holds as given
    (--kc, --steps, --wall, --set material.X / run.X, ...); the scene's value of every
    [material]/[run]/[protocol] key no option sets (of the keys both configs hold: one only
    one of them has comes from a tpms_dem of another version). What config.toml holds resolved (a
    vibration's peak acceleration as its amplitude, a direction as a unit vector, --config's
    file) is checked on the options themselves: they must be those the run was started with,
    kept in RUN.request.json (a run started before the studies kept it is checked on its
    config.toml only)."""
    cp = os.path.join(run, "config.toml")
    if not os.path.isfile(cp):
        raise RunError(f"'{run}' has a summary.json or checkpoint.bin but no config.toml ({REMEDY})")
    made_from = scene_of_config(cp)
    if made_from is None or os.path.realpath(made_from) != os.path.realpath(scene):
        raise RunError(f"'{run}' was made from the scene '{made_from}', not '{scene}' ({REMEDY})")
    made = _flat(read_toml(cp))
    text = scene_attribute(scene, "config_toml")
    try:
        want = _flat(tomllib.loads(text))
    except tomllib.TOMLDecodeError as e:
        raise RunError(f"'{scene}': its config is not valid TOML ({e})") from None
    for key, given in intended_values(pairs).items():
        if key not in UNCOMPARED_KEYS and not _same_setting(made.get(key), given):
            raise RunError(f"'{cp}': {key} is {made.get(key, 'not set')!r}, this study asks for {given!r}: the run "
                           f"was made with other settings ({REMEDY})")
    touched = touched_keys(pairs)
    # Keys both configs have: a key only one has is a tpms_dem of another version (the sweep
    # compares configs read back, with their defaults).
    for key in sorted(set(made) & set(want)):
        section = key.partition(".")[0]
        if key in UNCOMPARED_KEYS or key in touched or section in touched:
            continue
        if not _same_setting(made[key], want[key]):
            raise RunError(f"'{cp}': {key} is {made[key]!r}, the scene's (and this study's) is {want[key]!r}: the run "
                           f"was made with other settings ({REMEDY})")
    rp = request_path(run)
    if not os.path.exists(rp):
        return
    try:
        with open(rp, "r", encoding="utf-8") as f:
            old = json.load(f)
        old_pairs = sorted((str(n), str(v)) for n, v in old["options"])
        old_files = dict(old.get("files", {}))
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise RunError(f"'{rp}' is not what a study writes ({e}; remove it to take the run as it is)") from None
    new = request_of(scene, pairs)
    new_pairs = sorted((n, v) for n, v in pairs)
    same = len(old_pairs) == len(new_pairs) and all(
        a[0] == b[0] and _same_value(a[1], b[1]) for a, b in zip(old_pairs, new_pairs))
    if not same:
        was = " ".join(f"{n} {v}" for n, v in old_pairs) or "no options"
        now = " ".join(f"{n} {v}" for n, v in new_pairs) or "no options"
        raise RunError(f"'{run}' was started with {was}, this study asks for {now} ({REMEDY})")
    for path, digest in new["files"].items():
        if old_files.get(path) != digest:
            raise RunError(f"'{run}' was started with another '{path}' than this one ({REMEDY})")


def run_state(run, scene, options=()):
    """The studies' skip/resume rule, the sweep's (`tpms_dem sweep`: src/sweep/): 'done' where
    RUN has summary.json, 'resume' where it has checkpoint.bin (or is an ensemble of realizations,
    realizations.txt), else 'fresh'. A finished or
    stopped run made from another scene or with other settings is refused (RunError, see
    check_made_as_asked). For 'fresh', what is in the way goes only when it is a run of this
    scene that stopped before its first checkpoint (or an empty directory); anything else is
    refused. 'fresh' also records the request in RUN.request.json. options: the `evacuate`
    options besides --scene, --out and --resume (e.g. ['--kc', '35', '--threads', '2'])."""
    pairs = option_pairs(list(options))
    done = os.path.isfile(os.path.join(run, "summary.json"))
    if done or any(os.path.isfile(os.path.join(run, f)) for f in ("checkpoint.bin", "realizations.txt")):
        check_made_as_asked(run, scene, pairs)
        return "done" if done else "resume"
    if os.path.lexists(run):
        cp = os.path.join(run, "config.toml")
        if os.path.isdir(run) and not os.listdir(run):
            os.rmdir(run)
        elif os.path.isdir(run) and not os.path.islink(run) and os.path.isfile(cp):
            made_from = scene_of_config(cp)
            if made_from is None or os.path.realpath(made_from) != os.path.realpath(scene):
                raise RunError(f"'{run}' is a run of the scene '{made_from}', not '{scene}', that never reached a "
                               f"checkpoint ({REMEDY})")
            shutil.rmtree(run)  # a run of this scene that died before its first checkpoint
        else:
            raise RunError(f"'{run}' is in the way: not a run directory of this study ({REMEDY})")
    request = request_of(scene, pairs)
    tmp = request_path(run) + ".tmp"
    os.makedirs(os.path.dirname(os.path.abspath(tmp)), exist_ok=True)
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(request, f, indent=1)
        f.write("\n")
    os.replace(tmp, request_path(run))
    return "fresh"
