"""The live view (`log.live`, docs/live.md): the FMU's Foxglove WebSocket server, in fmpy, read by
a WebSocket client (the PyPI `websockets` package) that offers the `foxglove.sdk.v1`
subprotocol as the Foxglove app does."""

import base64
import json
import os
import struct
import time

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

from cablerobot_host.slave import Slave

SUBPROTOCOL = "foxglove.sdk.v1"
#: the MCAP log's topics and schemas (tests/host/test_mcap.py)
SCHEMAS = {
    "/tf": "foxglove.FrameTransforms",
    "/scene": "foxglove.SceneUpdate",
    "/log": "foxglove.Log",
    "/state": "cablerobot.State",
}


def live_slave(robot_fmu, name, port=0, rate=None):
    """An instance with the live view on `port` (0: a free one) and the file log off, initialized."""
    s = Slave(robot_fmu, name)
    fmu, vr = s.fmu, s.vr
    fmu.enterInitializationMode()
    fmu.setBoolean([vr["log.live"], vr["log.enabled"]], [True, False])
    fmu.setInteger([vr["log.live_port"]], [port])
    if rate is not None:
        fmu.setReal([vr["log.live_rate"]], [rate])
    return s


def bound_port(s):
    return s.fmu.getInteger([s.vr["log.live_port_bound"]])[0]


class Client:
    """A Foxglove WebSocket client: the server's info and advertised channels, subscriptions,
    the message data frames received (subscription id -> payloads, and their log times), the
    time messages and the playback states. `rcvbuf` shrinks its socket's receive buffer (bytes),
    so that a client that stops reading stalls the server's sends soon."""

    def __init__(self, port, rcvbuf=None):
        sock = None
        if rcvbuf is not None:
            import socket

            sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
            sock.connect(("127.0.0.1", port))
        # a stalled client sends no keepalive pings either (an unanswered one would close it)
        self.ws = connect(f"ws://127.0.0.1:{port}", subprotocols=[SUBPROTOCOL], open_timeout=5, sock=sock,
                          ping_interval=None if rcvbuf is not None else 20)
        self.info = None
        self.channels = {}
        self.data = {}
        self.stamps = {}
        self.clock = []
        self.playback = []
        self.closed = False
        deadline = time.monotonic() + 5
        while (self.info is None or len(self.channels) < len(SCHEMAS)) and time.monotonic() < deadline:
            self.handle(self.ws.recv(timeout=5))

    def handle(self, m):
        if isinstance(m, str):
            j = json.loads(m)
            if j["op"] == "serverInfo":
                self.info = j
            elif j["op"] == "advertise":
                for c in j["channels"]:
                    self.channels[c["topic"]] = c
        elif m[0] == 1:  # message data: opcode, subscription id, log time, payload
            sub, stamp = struct.unpack_from("<IQ", m, 1)
            self.data.setdefault(sub, []).append(m[13:])
            self.stamps.setdefault(sub, []).append(stamp)
        elif m[0] == 2:  # time: the server's clock (ns)
            self.clock.append(struct.unpack_from("<Q", m, 1)[0])
        elif m[0] == 5:  # playback state: status, time, speed, did seek, request id
            status, _, speed, _, n = struct.unpack_from("<BQfBI", m, 1)
            self.playback.append((status, speed, m[19:19 + n].decode()))

    def subscribe(self, topics):
        subs = [{"id": k, "channelId": self.channels[t]["id"]} for k, t in enumerate(topics)]
        self.ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))

    def drain(self, timeout=0.0, at_most=None):
        """Handle what arrived (waiting up to `timeout` for each message), until none is left,
        the server closed the connection, or `at_most` seconds passed (a running cablesim sends
        without a pause)."""
        deadline = None if at_most is None else time.monotonic() + at_most
        try:
            while deadline is None or time.monotonic() < deadline:
                self.handle(self.ws.recv(timeout=timeout))
        except TimeoutError:
            pass
        except ConnectionClosed:
            self.closed = True

    def close(self):
        self.ws.close()


def message_class(descriptor_set, name):
    """The protobuf message class `name` of a serialized FileDescriptorSet."""
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

    fds = descriptor_pb2.FileDescriptorSet.FromString(descriptor_set)
    pool = descriptor_pool.DescriptorPool()
    for f in fds.file:
        pool.Add(f)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(name))


def decode_state(channel, payload):
    """A /state payload decoded with the FileDescriptorSet the channel advertises."""
    assert channel["encoding"] == "protobuf" and channel["schemaEncoding"] == "protobuf"
    return message_class(base64.b64decode(channel["schema"]), channel["schemaName"]).FromString(payload)


def reinitialize(s, address=None):
    """fmi2Reset, then initialize again with the live view on (and the file log off)."""
    s.fmu.reset()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.fmu.setBoolean([s.vr["log.live"], s.vr["log.enabled"]], [True, False])
    if address is not None:
        s.fmu.setString([s.vr["log.live_address"]], [address])
    s.fmu.exitInitializationMode()


def test_a_foxglove_client_sees_the_logs_topics_and_the_state_as_it_runs(robot_fmu):
    rate = 20.0
    s = live_slave(robot_fmu, "live_topics", rate=rate)
    try:
        s.fmu.exitInitializationMode()
        port = bound_port(s)
        assert port > 0
        assert any(f"ws://127.0.0.1:{port}" in m for m in s.messages), s.messages
        c = Client(port)
        assert c.ws.subprotocol == SUBPROTOCOL
        # the simulation's clock; read only: no client publishing, parameters, services, assets
        # or playback control (the host sets the pace)
        assert c.info["capabilities"] == ["time"]
        assert {t: ch["schemaName"] for t, ch in c.channels.items()} == SCHEMAS
        c.subscribe(["/state", "/scene"])
        time.sleep(0.2)
        # 1 ms steps spread over about 0.6 s of wall-clock time
        t, start = 0.0, time.monotonic()
        while time.monotonic() - start < 0.6:
            s.fmu.doStep(t, 1e-3)
            t += 1e-3
            time.sleep(5e-4)
            c.drain()
        wall = time.monotonic() - start
        time.sleep(0.2)
        c.drain(0.1)
        states, scenes = c.data.get(0, []), c.data.get(1, [])
        # throttled to the rate (per topic), and not starved
        assert 0.5 * rate * wall <= len(states) <= rate * wall + 2, (len(states), wall)
        assert 1 <= len(scenes) <= rate * wall + 2, (len(scenes), wall)
        # at fmi2Terminate the last step goes out whatever the throttle said, and the view waits
        # for it to be sent
        s.fmu.terminate()
        c.drain(0.1)
        states = c.data[0]
        last = decode_state(c.channels["/state"], states[-1])
        assert abs(last.time - t) < 1e-9, (last.time, t)
        assert len(last.tension) == 12 and all(x > 0.0 for x in last.tension)
        # a time message (the simulation's clock: the log's epoch plus simulated time) with each
        # step sent, before its messages; the clock only goes forward
        assert set(c.stamps[0]) <= set(c.clock), (c.stamps[0][:3], c.clock[:3])
        assert all(b > a for a, b in zip(c.clock, c.clock[1:]))
        epoch = c.stamps[0][-1] - round(last.time * 1e9)
        for stamp, payload in zip(c.stamps[0], states):
            assert abs(stamp - epoch - decode_state(c.channels["/state"], payload).time * 1e9) < 1e3
        c.close()
        assert any("throttle skipped" in m for m in s.messages), s.messages
    finally:
        s.free()


def test_a_port_in_use_is_refused_with_the_port_and_the_advice(robot_fmu):
    a = live_slave(robot_fmu, "live_first")
    try:
        a.fmu.exitInitializationMode()
        port = bound_port(a)
        b = live_slave(robot_fmu, "live_second", port=port)
        try:
            with pytest.raises(FMICallException):
                b.fmu.exitInitializationMode()
            text = "\n".join(b.messages)
            assert f":{port}" in text and "0 to pick a free one" in text, text
        finally:
            b.free()
        # the first one serves on
        c = Client(port)
        assert set(c.channels) == set(SCHEMAS)
        c.close()
    finally:
        a.close()


def counts():
    return len(os.listdir("/proc/self/task")), len(os.listdir("/proc/self/fd"))


def thread_names():
    """The names of this process's threads (a thread may have exited between the listing and
    the read)."""
    names = []
    for t in os.listdir("/proc/self/task"):
        try:
            with open(f"/proc/self/task/{t}/comm") as f:
                names.append(f.read().strip())
        except OSError:
            pass
    return sorted(names)


def settled_counts(before, wait=5.0):
    """`counts()` once it equals `before`, or after `wait` seconds. A joined thread can stay
    listed in /proc for a moment after its join returned (the kernel wakes the joiner before it
    reaps the thread), so one reading can show a thread that is already gone; a leaked thread
    stays listed however long one waits."""
    deadline = time.monotonic() + wait
    now = counts()
    while now != before and time.monotonic() < deadline:
        time.sleep(0.05)
        now = counts()
    return now


def test_a_hundred_instances_with_live_views_leave_no_thread_or_socket(robot_fmu):
    """Instantiate, serve and free 100 times in one process from one extracted FMU (fmpy loads
    the library at each instance and unloads it at each free; the library pins itself once a
    live view started, docs/platforms.md)."""
    md = read_model_description(str(robot_fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(str(robot_fmu))
    before = None
    for k in range(101):
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f"cycle{k}")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.setBoolean([vr["log.live"], vr["log.enabled"]], [True, False])
        fmu.setInteger([vr["log.live_port"]], [0])
        fmu.exitInitializationMode()
        assert fmu.getInteger([vr["log.live_port_bound"]])[0] > 0
        if k == 50:
            # a connected client at free: its connection is closed with the server
            c = Client(fmu.getInteger([vr["log.live_port_bound"]])[0])
        fmu.doStep(0.0, 1e-3)
        fmu.terminate()
        fmu.freeInstance()
        if k == 50:
            c.close()
        if k == 0:
            # the first live view opened the runtime's process-wide pipe (kept, pinned)
            before = counts()
            names = thread_names()
    assert settled_counts(before) == before, (names, thread_names())


def test_reset_keeps_the_live_view_and_its_clients(robot_fmu):
    s = live_slave(robot_fmu, "live_reset")
    try:
        s.fmu.exitInitializationMode()
        port = bound_port(s)
        c = Client(port)
        c.subscribe(["/state"])
        time.sleep(0.1)
        s.fmu.doStep(0.0, 1e-3)
        time.sleep(0.1)
        c.drain(0.1)
        # before the reset: simulated time up to 1 ms
        before = [decode_state(c.channels["/state"], m).time for m in c.data.get(0, [])]
        assert before and max(before) <= 1e-3 + 1e-12, before
        reinitialize(s)
        assert bound_port(s) == port
        # the next run goes to 0.2 s in 1 ms steps, slowly enough for the 30 Hz throttle to let
        # some steps through: a /state beyond anything before the reset, with its log time (the
        # same epoch: the instance's), can only come from the run after it
        t = 0.0
        for _ in range(200):
            s.fmu.doStep(t, 1e-3)
            t += 1e-3
            time.sleep(5e-4)
        time.sleep(0.2)
        c.drain(0.1)
        after = [(decode_state(c.channels["/state"], m).time, stamp)
                 for m, stamp in zip(c.data[0][len(before):], c.stamps[0][len(before):])]
        assert any(x > 0.05 for x, _ in after), after
        assert max(stamp for _, stamp in after) > max(c.stamps[0][:len(before)]) + 50_000_000
        c.close()
    finally:
        s.close()


def test_garbage_huge_frames_and_a_hundred_connections_leave_the_instance_serving(robot_fmu):
    import socket

    s = live_slave(robot_fmu, "live_hostile")
    try:
        s.fmu.exitInitializationMode()
        port = bound_port(s)
        # raw TCP garbage, an HTTP request that is no WebSocket upgrade, and a dropped socket
        for payload in [b"\x00\xff" * 1000, b"GET / HTTP/1.1\r\nHost: x\r\n\r\n", b""]:
            with socket.create_connection(("127.0.0.1", port), timeout=2) as raw:
                raw.sendall(payload)
        # a client that speaks the protocol badly: unknown ops, broken JSON, a 4 MB frame
        bad = Client(port)
        for m in ['{"op": "no such op"}', "{not json", json.dumps({"op": "subscribe", "subscriptions": [{"id": 1, "channelId": 99999}]})]:
            bad.ws.send(m)
        try:
            bad.ws.send(b"\x02" + os.urandom(4 << 20))
        except Exception:
            pass  # the server may close this connection: that is its right
        # a hundred connections at once
        many = [Client(port) for _ in range(100)]
        t = 0.0
        for _ in range(200):
            s.fmu.doStep(t, 1e-3)
            t += 1e-3
        # a fresh client is served as usual
        good = Client(port)
        assert {t: ch["schemaName"] for t, ch in good.channels.items()} == SCHEMAS
        good.subscribe(["/state"])
        time.sleep(0.2)
        s.fmu.doStep(t, 1e-3)
        time.sleep(0.2)
        good.drain(0.2)
        assert len(good.data.get(0, [])) >= 1
        for c in many + [good]:
            c.close()
        try:
            bad.close()
        except Exception:
            pass
    finally:
        s.close()


def playback_request(command, speed, request_id):
    """A playback control request (binary opcode 3): command (0 play, 1 pause), speed, no seek."""
    rid = request_id.encode()
    return bytes([3, command]) + struct.pack("<fBQI", speed, 0, 0, len(rid)) + rid


def start_cablesim(tmp_path, stop_time, realtime):
    """`cablesim run` of the paper scenario cut to `stop_time` (10 ms outputs), with the live
    view from the scenario's [live] section (a free port, `realtime` times real time, None: as
    fast as it can): the process and the view's port."""
    import subprocess
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    scenario = tmp_path / "short.toml"
    text = (root / "fixtures/paper.toml").read_text()
    pace = "" if realtime is None else f"realtime = {realtime}\n"
    scenario.write_text(text.replace("stop_time = 20.0", f"stop_time = {stop_time}").replace(
        "output_interval = 0.001", "output_interval = 0.01") + f"\n[live]\nport = 0\n{pace}")
    exe = os.environ.get("CABLESIM", str(root / "target/release/cablesim"))
    cmd = [exe] if os.path.isfile(exe) else ["cargo", "run", "--locked", "--release", "--quiet", "--bin", "cablesim", "--"]
    p = subprocess.Popen(cmd + ["run", "--scenario", str(scenario), "--out", str(tmp_path / "out")],
                         cwd=root, stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    line = p.stderr.readline()
    assert "live view: ws://127.0.0.1:" in line, line
    return p, int(line.split("ws://127.0.0.1:")[1].split()[0])


def test_cablesim_live_paced_plays_pauses_and_sets_the_speed_from_the_playback_bar(tmp_path):
    p, port = start_cablesim(tmp_path, 3.0, 2.0)
    try:
        c = Client(port)
        assert sorted(c.info["capabilities"]) == ["playbackControl", "time"], c.info
        c.subscribe(["/state"])
        time.sleep(0.3)
        c.ws.send(playback_request(1, 2.0, "pause"))
        time.sleep(0.2)
        c.drain(0.1)
        assert (1, 2.0, "pause") in c.playback, c.playback  # paused
        states = lambda: [decode_state(c.channels["/state"], m).time for m in c.data.get(0, [])]
        at_pause = max(states())
        time.sleep(0.6)
        c.drain(0.1)
        # paused: at most the step under way when the pause landed (10 ms outputs); playing at
        # 2x the 0.8 s would have gone 1.6 s on
        assert max(states()) <= at_pause + 0.05, (at_pause, max(states()))
        assert p.poll() is None, "the run ended while paused"
        # play on at 8x
        c.ws.send(playback_request(0, 8.0, "play"))
        time.sleep(0.1)
        c.drain(0.1)
        assert (0, 8.0, "play") in c.playback, c.playback  # playing, at the new speed
        assert p.wait(timeout=30) == 0, p.stderr.read()
        c.drain(0.1)
        # the end: the run's last step, then "ended"
        assert max(states()) == 3.0, max(states())
        assert c.playback[-1][0] == 3, c.playback[-1]
        c.close()
    finally:
        if p.poll() is None:
            p.kill()
    assert (tmp_path / "out/trajectory.csv").exists()


def test_cablesim_live_unpaced_is_paced_once_a_client_asks(tmp_path):
    """A run without a realtime factor goes as fast as it can (about fifty simulated seconds
    per second here) until a client's request: from then on its speed paces the run."""
    p, port = start_cablesim(tmp_path, 20.0, None)
    try:
        c = Client(port)
        c.subscribe(["/state"])
        states = lambda: [decode_state(c.channels["/state"], m).time for m in c.data.get(0, [])]
        c.ws.send(playback_request(0, 1.0, "pace"))
        c.drain(0.1, at_most=0.3)
        assert (0, 1.0, "pace") in c.playback, c.playback
        at = max(states())
        c.drain(0.1, at_most=0.5)
        # at 1x about 0.5 s on; unpaced it would have gone tens of seconds or ended
        assert max(states()) - at < 2.0, (at, max(states()))
        assert p.poll() is None, "the run ended"
        c.ws.send(playback_request(0, 1000.0, "end"))
        assert p.wait(timeout=30) == 0, p.stderr.read()
        c.close()
    finally:
        if p.poll() is None:
            p.kill()


def test_cablesim_live_clamps_bad_speeds_and_the_last_of_two_clients_wins(tmp_path):
    """Speeds of 0, below 0, tiny (1e-21 s would overflow a wait of dt / speed), huge, infinite
    and not a number, sent with a pause so that the run stands meanwhile: each is clamped to
    0.01-1000x, or (not a number) keeps the speed, and the state says what applied. Then two
    clients' play and pause interleaved: each state goes to both, the last request wins."""
    p, port = start_cablesim(tmp_path, 3.0, 1.0)
    try:
        a, b = Client(port), Client(port)
        a.subscribe(["/state"])
        states = lambda: [decode_state(a.channels["/state"], m).time for m in a.data.get(0, [])]
        nan, inf = float("nan"), float("inf")
        bad = [(0.0, 0.01), (-3.0, 0.01), (1e-21, 0.01), (-inf, 0.01), (1e9, 1000.0),
               (inf, 1000.0), (nan, 1000.0), (2.5, 2.5), (nan, 2.5)]
        for k, (speed, applied) in enumerate(bad):
            a.ws.send(playback_request(1, speed, f"bad{k}"))
        time.sleep(0.3)
        a.drain(0.1, at_most=0.3)
        b.drain(0.1, at_most=0.3)
        for c in (a, b):
            got = [(st, sp) for st, sp, rid in c.playback if rid.startswith("bad")]
            expected = [(1, pytest.approx(applied, rel=1e-6)) for _, applied in bad]
            assert got == expected, got
        assert p.poll() is None, "cablesim ended"
        # interleaved: a pauses, b plays at 4x, a pauses, b plays at 2x
        for c, command, speed, rid in [(a, 1, 1.0, "a1"), (b, 0, 4.0, "b1"), (a, 1, 1.0, "a2"), (b, 0, 2.0, "b2")]:
            c.ws.send(playback_request(command, speed, rid))
            time.sleep(0.05)
        time.sleep(0.2)
        a.drain(0.1, at_most=0.3)
        b.drain(0.1, at_most=0.3)
        for c in (a, b):
            order = [(st, sp, rid) for st, sp, rid in c.playback if rid in ("a1", "b1", "a2", "b2")]
            assert order == [(1, 1.0, "a1"), (0, 4.0, "b1"), (1, 1.0, "a2"), (0, 2.0, "b2")], order
        # b's play won: the run goes on
        at = max(states())
        a.drain(0.1, at_most=0.3)
        assert max(states()) > at, (at, max(states()))
        b.ws.send(playback_request(0, 1000.0, "end"))
        assert p.wait(timeout=30) == 0, p.stderr.read()
        a.drain(0.1)
        b.drain(0.1)
        assert a.playback[-1][0] == 3 and b.playback[-1][0] == 3, (a.playback[-1], b.playback[-1])
        for c in (a, b):
            c.close()
    finally:
        if p.poll() is None:
            p.kill()


def test_cablesim_refuses_a_realtime_factor_outside_the_speed_range(tmp_path):
    from conftest import cablesim

    for x in ["0", "1e-21", "5000", "inf", "nan"]:
        r = cablesim("run", "--scenario", "paper", "--out", tmp_path / "out", "--live", "--live-port", "0",
                     "--realtime", x, check=False)
        assert r.returncode == 2 and "--realtime" in r.stderr and "from 0.01 to 1000" in r.stderr, (x, r.stderr)


def test_the_shipped_layouts_plots_run_on_simulated_time():
    """Every Plot panel of examples/foxglove/cable-robot.layout.json plots against
    `/state.time` (docs/live.md: the same in a file and live, whichever viewer and clock)."""
    from pathlib import Path

    layout = json.loads((Path(__file__).resolve().parents[2] / "examples/foxglove/cable-robot.layout.json").read_text())
    plots = {k: v for k, v in layout["configById"].items() if k.startswith("Plot!")}
    assert len(plots) >= 3, list(layout["configById"])
    for k, v in plots.items():
        assert v["xAxisVal"] == "custom" and v["xAxisPath"] == {"value": "/state.time", "enabled": True}, k


def test_off_by_default_no_thread_or_socket_starts(robot_fmu):
    s = Slave(robot_fmu, "live_off")
    try:
        s.fmu.enterInitializationMode()
        s.fmu.setBoolean([s.vr["log.enabled"]], [False])
        before = counts()
        s.fmu.exitInitializationMode()
        s.fmu.doStep(0.0, 1e-3)
        assert counts() == before
        assert bound_port(s) == 0
    finally:
        s.close()


def test_a_non_loopback_address_is_warned_about_once(robot_fmu):
    s = live_slave(robot_fmu, "live_any")
    try:
        s.fmu.setString([s.vr["log.live_address"]], ["0.0.0.0"])
        s.fmu.exitInitializationMode()
        warned = [m for m in s.messages if "not a loopback address" in m]
        assert len(warned) == 1, s.messages
        reinitialize(s, address="0.0.0.0")
        assert len([m for m in s.messages if "not a loopback address" in m]) == 1
    finally:
        s.close()


def test_a_process_that_exits_without_freeing_a_serving_instance_does_not_hang(robot_fmu, tmp_path):
    import subprocess
    import sys

    script = tmp_path / "leave.py"
    script.write_text(f"""
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
md = read_model_description({str(robot_fmu)!r})
vr = {{v.name: v.valueReference for v in md.modelVariables}}
fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract({str(robot_fmu)!r}),
                modelIdentifier=md.coSimulation.modelIdentifier, instanceName="left")
fmu.instantiate()
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.setBoolean([vr["log.live"], vr["log.enabled"]], [True, False])
fmu.setInteger([vr["log.live_port"]], [0])
fmu.exitInitializationMode()
fmu.doStep(0.0, 1e-3)
print(fmu.getInteger([vr["log.live_port_bound"]])[0])
""")
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert int(r.stdout.split()[-1]) > 0


def test_live_values_equal_the_mcap_of_the_same_run_at_the_same_log_times(robot_fmu, tmp_path):
    from mcap.reader import make_reader

    path = tmp_path / "same.mcap"
    s = live_slave(robot_fmu, "live_same")
    try:
        fmu, vr = s.fmu, s.vr
        fmu.setBoolean([vr["log.enabled"]], [True])
        fmu.setString([vr["log.path"]], [str(path)])
        fmu.setInteger([vr["log.decimation"]], [1])
        fmu.exitInitializationMode()
        c = Client(bound_port(s))
        c.subscribe(["/state", "/tf"])
        time.sleep(0.2)
        t = 0.0
        for _ in range(400):
            fmu.doStep(t, 1e-3)
            t += 1e-3
            time.sleep(5e-4)
        time.sleep(0.2)
        c.drain(0.1)
        fmu.terminate()
    finally:
        s.free()
    live_states = c.data.get(0, [])
    live_tf = c.data.get(1, [])
    assert len(live_states) >= 3 and len(live_tf) >= 3, (len(live_states), len(live_tf))
    logged = {}
    with open(path, "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages(topics=["/state"]):
            logged[message.log_time] = (decode_state_schema(schema, message.data), message.data)
    for payload in live_states:
        m = decode_state(c.channels["/state"], payload)
        ref, data = logged[round(m.time * 1e9) + epoch_of(logged, m)]
        assert list(m.tension) == list(ref.tension) and list(m.error) == list(ref.error), m.time
        assert payload == data, m.time  # every field, bit for bit
    c.close()


def decode_state_schema(schema, data):
    return message_class(schema.data, schema.name).FromString(data)


def epoch_of(logged, m):
    """The log's epoch (ns): the log time of the logged message with the same simulated time."""
    for log_time, (ref, _) in logged.items():
        if ref.time == m.time:
            return log_time - round(m.time * 1e9)
    raise AssertionError(f"no logged /state at t = {m.time}")


def test_a_client_that_never_reads_does_not_stop_the_steps_and_the_skips_grow(robot_fmu):
    """A client with a 4 KB receive buffer subscribes to everything and stops reading, while 1 ms
    steps go for 1.5 s of wall-clock time with the throttle at 10 kHz: the server is handed
    thousands of steps of /state, /tf, /scene and a time message, far more than the socket
    buffers and the crate's queues (1024 messages) hold. The crate drops for this client (or disconnects it,
    once its queue of control messages, the time messages among them, is full), and the steps
    go on. A send that waited for the client would stall the steps, which run in a thread with a
    deadline."""
    import threading

    rate, wall = 1e4, 1.5
    s = live_slave(robot_fmu, "live_stalled", rate=rate)
    stepped = threading.Event()
    n = 0
    try:
        s.fmu.exitInitializationMode()
        c = Client(bound_port(s), rcvbuf=4096)
        c.subscribe(["/state", "/tf", "/scene", "/log"])
        time.sleep(0.2)

        def steps():
            nonlocal n
            t, start = 0.0, time.monotonic()
            while time.monotonic() - start < wall:
                s.fmu.doStep(t, 1e-3)
                t += 1e-3
                n += 1
            stepped.set()

        worker = threading.Thread(target=steps, daemon=True)
        worker.start()
        # never read while the steps go
        assert stepped.wait(60), "the steps stalled behind a client that does not read"
        s.fmu.terminate()
        report = [m for m in s.messages if "throttle skipped" in m]
        assert report, s.messages
        skipped = [int(x.split()[1]) for x in report[-1].rsplit(": ", 1)[1].split(", ")]
        assert len(skipped) == 3 and min(skipped) > 100, report[-1]
        # what the server was handed for this client against what reached it: the steps (and
        # the initialization's outputs) less the throttle's skips
        sent = n + 1 - skipped[0]
        assert sent > 2000, (sent, n, skipped)  # far beyond what the buffers and the queue hold
        c.drain(0.5)
        got = len(c.data.get(0, []))
        print(f"{n} steps, {sent} /state handed to the server, {got} read, disconnected: {c.closed}")
        assert got < sent, (got, sent, c.closed)
        try:
            c.close()
        except Exception:
            pass  # the server may have disconnected it
    finally:
        if stepped.is_set():
            s.free()


def test_the_sdk_subprotocols_are_spoken_and_the_old_websocket_v1_is_not(robot_fmu):
    from websockets.exceptions import InvalidHandshake

    s = live_slave(robot_fmu, "live_protocols")
    try:
        s.fmu.exitInitializationMode()
        url = f"ws://127.0.0.1:{bound_port(s)}"
        for offered in (["foxglove.sdk.v1.1"], ["foxglove.sdk.v1.1", "foxglove.sdk.v1"]):
            with connect(url, subprotocols=offered, open_timeout=5) as ws:
                assert ws.subprotocol in offered
                ops = set()
                deadline = time.monotonic() + 5
                while not {"serverInfo", "advertise"} <= ops and time.monotonic() < deadline:
                    m = ws.recv(timeout=5)
                    if isinstance(m, str):
                        ops.add(json.loads(m)["op"])
                assert {"serverInfo", "advertise"} <= ops, (offered, ops)
        # what Foxglove Studio up to 1.87 and Lichtblick before 1.22.0 offer: refused with
        # HTTP 400 (docs/live.md, "Viewers")
        with pytest.raises(InvalidHandshake) as refused:
            connect(url, subprotocols=["foxglove.websocket.v1"], open_timeout=5).close()
        assert refused.value.response.status_code == 400, refused.value
    finally:
        s.close()
