"""Writing HOTM inputs for the verification cases.

A case keeps its input as a template `input.xml.in` next to case.py, with placeholders `@NAME@`;
render_template() fills them (numbers in round-trip precision) and refuses a template with a placeholder
left unfilled or a value that the template does not use, so that a typo cannot silently fall back to a
default.
"""

import os
import re
import subprocess

__all__ = ["fmt", "render_template", "hotm_parameter_allowed", "hotm_executable", "refinement_series"]

_PLACEHOLDER = re.compile(r"@([A-Z][A-Z0-9_]*)@")


def fmt(value):
    """A value as HOTM's strict literal checker accepts it: floats in round-trip precision ('1e-05',
    '2.5e-06'), ints as ints, bools as true/false, sequences as {a, b, c}, strings unchanged."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "{" + ", ".join(fmt(v) for v in value) + "}"
    return str(value)


def _xml_escape(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")


def render_template(template_path, out_path, **values):
    """Write template_path with every @NAME@ replaced by fmt(values[NAME]) (XML-escaped) to out_path."""
    with open(template_path) as f:
        text = f.read()
    used = set(_PLACEHOLDER.findall(text))
    missing = sorted(used - set(values))
    unused = sorted(set(values) - used)
    if missing or unused:
        raise ValueError(f"{template_path}: placeholders without a value: {missing or 'none'}; "
                         f"values without a placeholder: {unused or 'none'}")
    text = _PLACEHOLDER.sub(lambda m: _xml_escape(fmt(values[m.group(1)])), text)
    os.makedirs(os.path.dirname(os.path.abspath(out_path)), exist_ok=True)
    with open(out_path, "w") as f:
        f.write(text)
    return out_path


def refinement_series(h_coarse, level):
    """The element sizes of a case: h, h / sqrt 2, h / 2 (CI), then h / (2 sqrt 2), h / 4 (long)."""
    import math
    hs = [h_coarse, h_coarse / math.sqrt(2.0), h_coarse / 2.0]
    if level == "long":
        hs += [h_coarse / (2.0 * math.sqrt(2.0)), h_coarse / 4.0]
    return hs


def hotm_executable():
    """The hotm the verification driver runs (it exports HOTM_VERIFY_HOTM), else 'hotm' on PATH."""
    return os.environ.get("HOTM_VERIFY_HOTM", "hotm")


_REFERENCE_CACHE = {}


def hotm_parameter_allowed(parameter, value=None):
    """True if the hotm being verified documents `parameter` (a parameter name as it appears in
    `hotm --list-types-markdown`) and, if value is given, lists it among the allowed values. Lets a case use a
    feature (e.g. "Time Integrator" = "BDF2") only when the executable has it."""
    exe = hotm_executable()
    if exe not in _REFERENCE_CACHE:
        try:
            _REFERENCE_CACHE[exe] = subprocess.run([exe, "--list-types-markdown"], capture_output=True, text=True,
                                                   timeout=60).stdout
        except (OSError, subprocess.SubprocessError):
            _REFERENCE_CACHE[exe] = ""
    for line in _REFERENCE_CACHE[exe].splitlines():
        if line.startswith(f"| `{parameter}` |"):
            return value is None or f"'{value}'" in line
    return False
