"""The packaged Windows DLL, tested rather than only built: tests/platforms/fmuhost.c, compiled
with mingw-w64 for Windows and run under Wine (wine64), goes through the FMI lifecycle with the
paper scenario (rotator.down = sin(0.5 pi t), v_down and a_down exact, 1 ms steps) and must give
the tensions of the same host compiled natively against the packaged Linux .so, within 1e-9
relative. The step log it writes is read back with the `mcap` package.

Needs x86_64-w64-mingw32-gcc, its objdump and wine64 (scripts/cross-tools.sh --wine installs
them; `make test-platforms` runs it). The bcryptprimitives.dll beside the Windows host is a
shim for Wine 8 (tests/platforms/prng_shim.c), never part of the .fmu.
"""

import os
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader

from cablerobot_host import runs as cablehost

HERE = Path(__file__).resolve().parent
MINGW = "x86_64-w64-mingw32-gcc"
STOP = {"TwoStageCableRobot": 3.0, "ShipMotion": 3.0, "Vessel": 3.0}
DT = 1e-3
RTOL = 1e-9


def wine_binary():
    for cand in ("/usr/lib/wine/wine64", shutil.which("wine64"), shutil.which("wine")):
        if cand and os.access(cand, os.X_OK):
            return cand
    raise FileNotFoundError("no wine64: run scripts/cross-tools.sh --wine")


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    return r


@pytest.fixture(scope="session")
def hosts(tmp_path_factory):
    """The test host built for Linux and for Windows, the shim, and a fresh Wine prefix."""
    out = tmp_path_factory.mktemp("hosts")
    src = HERE / "fmuhost.c"
    flags = ["-O2", "-std=c99", "-Wall", "-Wextra", "-Werror"]
    run(["gcc", *flags, "-o", out / "fmuhost", src, "-ldl", "-lm"])
    win = out / "win"
    win.mkdir()
    run([MINGW, *flags, "-o", win / "fmuhost.exe", src])
    run([MINGW, *flags, "-shared", "-o", win / "bcryptprimitives.dll", HERE / "prng_shim.c",
         "-ladvapi32"])
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    env.update(
        WINEPREFIX=str(out / "wineprefix"),
        WINEDEBUG="-all",
        # no Mono or Gecko installer prompts; the shim beside the host, not a builtin
        WINEDLLOVERRIDES="mscoree,mshtml=;bcryptprimitives=n",
    )
    wine = wine_binary()
    run([wine, "wineboot", "--init"], env=env)
    yield out / "fmuhost", win / "fmuhost.exe", wine, env
    server = Path(wine).with_name("wineserver64")
    server = server if server.exists() else shutil.which("wineserver")
    if server:
        subprocess.run([server, "-k"], env=env, timeout=60)


def variables(root):
    """name -> (value reference, type, causality) from the unpacked modelDescription.xml."""
    md = ET.parse(root / "modelDescription.xml").getroot()
    out = {}
    for sv in md.iter("ScalarVariable"):
        kind = next(iter(sv)).tag
        out[sv.get("name")] = (int(sv.get("valueReference")), kind, sv.get("causality"))
    return md.get("guid"), out


def windows_path(p: Path) -> str:
    return "Z:" + str(p).replace("/", "\\")


def simulate(ident, root, hosts, tmp_path):
    """Runs the scenario with both hosts; returns (output names, Linux rows, Windows rows,
    Linux run folder, Windows run folder)."""
    linux_host, win_host, wine, env = hosts
    guid, vars_ = variables(root)
    names = [n for n, (_, kind, c) in vars_.items() if c == "output" and kind == "Real"]
    args = ["outputs=" + ",".join(str(vars_[n][0]) for n in names)]
    if "rotator.down" in vars_ and vars_["rotator.down"][2] == "input":
        args.append("heave=" + ",".join(str(vars_[f"rotator.{n}"][0])
                                        for n in ("down", "v_down", "a_down")))
    if "log.path" in vars_:
        args.append(f"string={vars_['log.path'][0]}:step.mcap")
    if "receiver.enabled" in vars_:
        # ShipMotion's set point on a second ship's deck (target.*): moving, so compared too
        args.append(f"boolean={vars_['receiver.enabled'][0]}:1")
    stop = str(STOP[ident])
    runs = {}
    for platform in ("linux", "windows"):
        d = tmp_path / platform
        d.mkdir()
        if platform == "linux":
            lib = root / "binaries" / "linux64" / f"{ident}.so"
            cmd = [linux_host, lib, guid, (root / "resources").as_uri(), "robot", stop, str(DT),
                   "out.csv", *args]
            e = None
        else:
            lib = root / "binaries" / "win64" / f"{ident}.dll"
            cmd = [wine, win_host, windows_path(lib), guid,
                   "file:///" + windows_path(root / "resources").replace("\\", "/"), "robot",
                   stop, str(DT), "out.csv", *args]
            e = env
        assert lib.is_file(), f"the .fmu has no {lib.relative_to(root)}"
        r = run([str(c) for c in cmd], cwd=d, env=e)
        assert f"{round(float(stop) / DT)} steps" in r.stdout, r.stdout
        runs[platform] = np.loadtxt(d / "out.csv", delimiter=",", ndmin=2)
    return names, runs["linux"], runs["windows"], tmp_path / "linux", tmp_path / "windows"


@pytest.fixture(scope="session")
def packaged_robot(tmp_path_factory):
    """The robot's .fmu, unpacked (for the step-log test, which needs no ShipMotion run)."""
    root = tmp_path_factory.mktemp("robot-fmu")
    with zipfile.ZipFile(cablehost.require(cablehost.robot_fmu())) as z:
        z.extractall(root)
    return "TwoStageCableRobot", root


@pytest.fixture(scope="session")
def robot_runs(packaged_robot, hosts, tmp_path_factory):
    ident, root = packaged_robot
    return simulate(ident, root, hosts, tmp_path_factory.mktemp("robot-runs"))


def pe_exports(dll):
    """The names the DLL exports, read by mingw-w64's objdump."""
    r = run(["x86_64-w64-mingw32-objdump", "-p", str(dll)])
    table = r.stdout.split("[Ordinal/Name Pointer] Table", 1)
    assert len(table) == 2, f"{dll.name} has no export table"
    return re.findall(r"^\s+\[\s*\d+\]\s+(\S+)\s*$", table[1].split("\n\n", 1)[0], re.M)


def test_dll_is_a_64_bit_windows_library_exporting_exactly_the_fmi_functions(packaged, hosts):
    ident, root = packaged
    dll = root / "binaries" / "win64" / f"{ident}.dll"
    data = dll.read_bytes()
    assert data[:2] == b"MZ", f"{dll.name} is not a PE file"
    pe = int.from_bytes(data[0x3C:0x40], "little")
    assert data[pe:pe + 4] == b"PE\0\0"
    machine = int.from_bytes(data[pe + 4:pe + 6], "little")
    characteristics = int.from_bytes(data[pe + 22:pe + 24], "little")
    assert machine == 0x8664, f"{dll.name}: machine {machine:#x}, not x86-64"
    assert characteristics & 0x2000, f"{dll.name} is not a DLL"
    exports = pe_exports(dll)
    # the 27 functions of FMI 2.0 common + Co-Simulation, and no Rust or C library symbols
    assert len(exports) >= 27 and all(e.startswith("fmi2") for e in exports), exports
    for f in ("fmi2Instantiate", "fmi2DoStep", "fmi2GetReal", "fmi2SerializeFMUstate"):
        assert f in exports


def test_dll_needs_only_windows_system_libraries(packaged, hosts):
    ident, root = packaged
    r = run(["x86_64-w64-mingw32-objdump", "-p", str(root / "binaries" / "win64" / f"{ident}.dll")])
    dlls = {d.lower() for d in re.findall(r"DLL Name: (\S+)", r.stdout)}
    system = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll",
              "bcryptprimitives.dll", "advapi32.dll", "api-ms-win-core-synch-l1-2-0.dll"}
    # no libgcc_s_seh-1.dll, libwinpthread-1.dll or other mingw runtime the .fmu does not carry
    assert dlls <= system, f"{ident}.dll imports {sorted(dlls - system)}"


def test_windows_run_equals_the_linux_run(packaged, hosts, tmp_path):
    ident, root = packaged
    names, lin, win, _, _ = simulate(ident, root, hosts, tmp_path)
    steps = round(STOP[ident] / DT)
    assert lin.shape == win.shape == (steps + 1, len(names) + 1), (lin.shape, win.shape)
    assert np.array_equal(lin[:, 0], win[:, 0]), "the hosts' communication points differ"
    assert np.isfinite(lin).all() and np.isfinite(win).all()
    moving, worst_tension = 0, 0.0
    for j, n in enumerate(names, start=1):
        a, b = win[:, j], lin[:, j]
        scale = np.maximum(np.maximum(np.abs(a), np.abs(b)), 1e-300)
        if n.endswith(".tension"):
            rel = np.abs(a - b) / scale  # every sample, relative to itself
        else:
            # relative to the signal's size, as tests/host does: outputs that are zero by
            # symmetry carry rounding noise (1e-20 m) that no relative measure can hold
            rel = np.abs(a - b) / max(np.abs(b).max(), 1.0)
        worst = int(np.argmax(rel))
        assert rel[worst] <= RTOL, (f"{ident} {n} at t = {lin[worst, 0]}: Windows {a[worst]!r}, "
                                    f"Linux {b[worst]!r} ({rel[worst]:.2e} relative)")
        moving += np.ptp(b) > 0
        if n.endswith(".tension"):
            worst_tension = max(worst_tension, rel[worst])
    # the comparison means something: the outputs move over the run
    assert moving >= len(names) // 2, f"only {moving} of {len(names)} outputs change"
    if ident == "TwoStageCableRobot":
        t = [j for j, n in enumerate(names, start=1) if n.endswith(".tension")]
        assert len(t) == 12 and (win[:, t] > 0).all(), "tensions must stay positive"
        print(f"{ident}: largest relative tension difference Windows/Linux {worst_tension:.1e}, "
              f"{int((win[:, 1:] != lin[:, 1:]).sum())} of {win[:, 1:].size} values not bit-equal")
    else:
        print(f"{ident}: {int((win[:, 1:] != lin[:, 1:]).sum())} of {win[:, 1:].size} values not bit-equal")


_classes = {}


def decode(schema, message):
    """A protobuf message decoded with the FileDescriptorSet stored in its schema record."""
    cls = _classes.get(schema.id)
    if cls is None:
        from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

        fds = descriptor_pb2.FileDescriptorSet.FromString(schema.data)
        pool = descriptor_pool.DescriptorPool()
        for f in fds.file:
            pool.Add(f)
        cls = message_factory.GetMessageClass(pool.FindMessageTypeByName(schema.name))
        _classes[schema.id] = cls
    return cls.FromString(message.data)


def read_log(path):
    assert path.is_file(), f"no step log at {path}"
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None, f"{path}: no summary section (not finished)"
        counts, states = {}, []
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic == "/state":
                states.append(decode(schema, message))
        assert sum(counts.values()) == summary.statistics.message_count
    return counts, states


def test_windows_step_log_reads_back_with_the_run_tensions(robot_runs):
    names, _, win, linux_dir, windows_dir = robot_runs
    counts, states = read_log(windows_dir / "step.mcap")
    linux_counts, _ = read_log(linux_dir / "step.mcap")
    assert counts == linux_counts, f"Windows log {counts}, Linux log {linux_counts}"
    # the default log.decimation logs every 20th step (docs/logging.md)
    assert counts["/state"] >= round(STOP["TwoStageCableRobot"] / DT) // 20, counts
    cols = [names.index(f"cable[{i}].tension") + 1 for i in range(1, 13)]
    by_time = {round(row[0] / DT): row for row in win}
    checked = 0
    for s in states:
        k = round(s.time / DT)
        if k in by_time and abs(s.time - k * DT) < 1e-9:
            assert list(s.tension) == list(by_time[k][cols]), f"/state at t = {s.time}"
            checked += 1
    assert checked >= len(states) - 1 > 100, f"{checked} of {len(states)} /state messages checked"


def test_the_windows_dll_starts_and_stops_a_live_view(packaged_robot, hosts, tmp_path):
    """Under Wine: log.live on a free port, 100 steps, then fmi2Terminate (the throttle's report)
    and fmi2FreeInstance, which stops the server and joins its thread; the host exits."""
    ident, root = packaged_robot
    _, win_host, wine, env = hosts
    guid, vars_ = variables(root)
    lib = root / "binaries" / "win64" / f"{ident}.dll"
    args = [f"boolean={vars_['log.live'][0]}:1", f"boolean={vars_['log.enabled'][0]}:0",
            f"integer={vars_['log.live_port'][0]}:0", "logging=1"]
    cmd = [wine, win_host, windows_path(lib), guid,
           "file:///" + windows_path(root / "resources").replace("\\", "/"), "live", "0.1",
           str(DT), "out.csv", *args]
    r = run([str(c) for c in cmd], cwd=tmp_path, env=env)
    assert "100 steps" in r.stdout, r.stdout
    bound = re.search(r"live view: ws://127\.0\.0\.1:(\d+)", r.stderr)
    assert bound and int(bound.group(1)) > 0, r.stderr
    assert "throttle skipped" in r.stderr, r.stderr
