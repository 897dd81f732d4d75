"""tpms_dem run directories as Python objects, for figures.py, run_table.py, accuracy_study.py
and the study scripts (study.py).

    import tpms_runs
    run = tpms_runs.RunDir("out/lattices/schwarz_p_2x2x2_kc0")
    run.config             # config.toml, parsed (None when the directory has none)
    run.summary            # summary.json, parsed; None while the run is unfinished
    run.finished           # summary.json is there
    run.retention          # retention.csv: .t_norm, .percent, .step, .count arrays, .at(t_norm)
    run.retention_at(1.0)  # linear between outputs; NaN beyond the curve's end
    run.band               # an ensemble's (retention_band.csv): .q1, .q3, .lo, .hi; None for one run
    run.cells              # an array's per-cell retention (retention_cells.csv, summary's cell_retention)
    run.label()            # "Schwarz-P, $k_c$ = 0 kJ/m$^3$, particles wall"

A run directory is what `tpms_dem evacuate` writes (retention.csv, config.toml, summary.json
once finished, paper_times/slice_<k>.csv and histogram_<k>.csv, retention_cells.csv). Every
reader raises RunError for a missing or damaged file, with a one-line message naming its path.

The studies' skip/resume rule, run_state(), is here too: the rule of `tpms_dem sweep`
(`tpms_dem sweep`: src/sweep/), for study scripts that start `tpms_dem evacuate` one run at a
time.

The modules: files (the readers, RunError), curves (retention curves, the study's), paper (the
paper's times and their files), cells (an array's cells), labels (names of runs), rundir
(RunDir), state (the skip/resume rule). Their public names are all here, `from tpms_runs import
RunDir` as well as `tpms_runs.RunDir`. The importers set sys.dont_write_bytecode (no
__pycache__ in the source tree or the installed share/).
"""

from .cells import Cells, read_cells_csv, summary_cells
from .cli import run_command
from .curves import Band, HERE, PAPER_CURVES, Curve, paper_curve, read_curve, study_curve
from .files import (RunError, parse_header_comment, parse_length_m, read_csv_table, read_json,
                    read_number_file, read_toml, scene_attribute, scene_of_config)
from .labels import TYPE_NAMES, run_names, split_labels
from .paper import PAPER_TIMES, T_LABEL, Histograms, PaperTime, Slice
from .rundir import RunDir, find_runs, load_runs
from .state import (DIRECT_OPTIONS, LENGTH, OPTION_KEYS, PROTOCOL_OPTIONS, REMEDY, UNCOMPARED_KEYS,
                    UNCOMPARED_OPTIONS, check_made_as_asked, intended_values, option_pairs, request_of,
                    request_path, run_state, touched_keys)

__all__ = [
    "PAPER_TIMES", "TYPE_NAMES", "T_LABEL", "HERE", "PAPER_CURVES", "RunError", "parse_length_m",
    "parse_header_comment", "read_csv_table", "read_json", "read_toml", "read_number_file", "scene_attribute",
    "Band", "Curve", "paper_curve", "study_curve", "read_curve", "PaperTime", "Slice", "Histograms", "Cells",
    "read_cells_csv", "summary_cells", "scene_of_config", "RunDir", "load_runs", "find_runs", "split_labels",
    "run_names", "OPTION_KEYS", "PROTOCOL_OPTIONS", "UNCOMPARED_OPTIONS", "UNCOMPARED_KEYS", "REMEDY",
    "option_pairs", "touched_keys", "DIRECT_OPTIONS", "LENGTH", "intended_values", "request_of", "request_path",
    "check_made_as_asked", "run_state", "run_command",
]
