"""One case: cablesim in its own process, its summary kept in DIR/cases/ID.json.

This is the function the Dask workers run. It writes its record itself (temp file, then
rename), so a case that finished is on disk even when the campaign is killed right after.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
from pathlib import Path

from cableops import cause

# cablesim's exit codes (tools/src/bin/cablesim.rs)
COMPLETED, TOOL_FAILURE, BAD_INPUT, CONTROL_LOST = 0, 1, 2, 3

# A case's status: how the process ended.
OK = "completed"  # the run reached its stop time
LOST = "control_lost"  # a result: the robot lost control
CRASHED = "crashed"  # killed by a signal or an unexpected exit code
TIMEOUT = "timeout"  # killed after the campaign's timeout
ERROR = "error"  # cablesim refused the input or failed to write


def write_atomic(path: Path, text: str) -> None:
    """Writes `text` to `path` so that readers see the old file or the whole new one."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def read_record(path: Path) -> dict | None:
    """A finished case's record, or None when there is none (or a torn one)."""
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def run_case(spec: dict) -> dict:
    """Runs one case. `spec`: id, case (the fields), scenario (TOML text), cablesim (path),
    timeout (s), cases_dir. Returns the record it wrote."""
    cases_dir = Path(spec["cases_dir"])
    record_path = cases_dir / f"{spec['id']}.json"
    started = time.monotonic()
    work = Path(tempfile.mkdtemp(prefix=f"cableops-{spec['id']}-"))
    record = {"id": spec["id"], "case": spec["case"]}
    try:
        scenario = work / "scenario.toml"
        scenario.write_text(spec["scenario"])
        try:
            proc = subprocess.run(
                [spec["cablesim"], "run", "--scenario", str(scenario), "--out", str(work)],
                stdin=subprocess.DEVNULL,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.PIPE,
                timeout=spec["timeout"],
                text=True,
            )
            code, stderr = proc.returncode, proc.stderr
        except subprocess.TimeoutExpired as e:
            code, stderr = None, (e.stderr or b"").decode(errors="replace")
        except OSError as e:
            code, stderr = None, f"cannot start {spec['cablesim']}: {e}"
            record["status"] = ERROR
        summary = None
        if code in (COMPLETED, CONTROL_LOST):
            try:
                summary = json.loads((work / "summary.json").read_text())
            except (OSError, ValueError) as e:
                stderr += f"\nsummary.json unreadable: {e}"
        if "status" in record:
            pass
        elif code is None:
            record["status"] = TIMEOUT
            stderr += f"\nkilled after the timeout of {spec['timeout']} s"
        elif code == COMPLETED and summary is not None:
            record["status"] = OK
        elif code == CONTROL_LOST and summary is not None:
            record["status"] = LOST
        elif code in (TOOL_FAILURE, BAD_INPUT):
            record["status"] = ERROR
        else:
            record["status"] = CRASHED
            if code < 0:
                stderr += f"\nkilled by signal {signal.Signals(-code).name}"
            else:
                stderr += f"\nexit code {code}"
        record["exit_code"] = code
        record["summary"] = summary
        if summary is not None and "\n[receiver]\n" in spec["scenario"]:
            # what the cables and drives can reach along the task: the failure's cause (cause.py;
            # on a set point fixed in A `cablesim reach` would run the closed loop again)
            record["reach"] = cause.reach_figures(spec["cablesim"], str(scenario), spec["timeout"])
        record["stderr"] = stderr[-2000:]
        record["wall_time"] = time.monotonic() - started
        record["worker_pid"] = os.getpid()
        write_atomic(record_path, json.dumps(record, indent=1))
        return record
    finally:
        shutil.rmtree(work, ignore_errors=True)
