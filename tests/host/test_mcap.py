"""The FMU's MCAP step log, read back with the PyPI `mcap` package after an fmpy run."""

from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader

import cablerobot_host as host

STOP = 1.0
DT = 1e-3
DECIMATION = 4
SCENE_RATE = 10.0
EPOCH = 1_700_000_000.0  # s since the Unix epoch: 2023-11-14T22:13:20Z

SCHEMAS = {
    "/tf": "foxglove.FrameTransforms",
    "/scene": "foxglove.SceneUpdate",
    "/log": "foxglove.Log",
    "/state": "cablerobot.State",
}


@pytest.fixture(scope="module")
def logged(robot_fmu, names, tmp_path_factory):
    """A 1 s paper run with the log on, every 4th step, the scene at 10 Hz, a fixed epoch."""
    path = tmp_path_factory.mktemp("mcap") / "run.mcap"
    data = host.simulate(
        robot_fmu,
        STOP,
        host.heave_input(names, STOP, DT),
        DT,
        start_values={
            "log.decimation": DECIMATION,
            "log.scene_rate": SCENE_RATE,
            "log.epoch": EPOCH,
        },
        log_path=path,
    )
    assert path.is_file(), f"the FMU wrote no log at log.path = {path}"
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        messages = [(s, c, m) for s, c, m in reader.iter_messages(log_time_order=False)]
        metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
        attachments = [a.name for a in reader.iter_attachments()]
    return data, path, summary, messages, metadata, attachments


def by_topic(messages, topic):
    return [(s, m) for s, c, m in messages if c.topic == topic]


def test_the_file_is_indexed_and_names_foxglove_schemas(logged):
    _, _, summary, _, _, attachments = logged
    assert summary is not None, "no summary section: the file was not finished"
    topics = {c.topic: summary.schemas[c.schema_id].name for c in summary.channels.values()}
    for topic, schema in SCHEMAS.items():
        assert topics.get(topic) == schema, f"{topic}: schema {topics.get(topic)!r}, expected {schema!r}"
    assert any("modelDescription" in a for a in attachments), f"attachments: {attachments}"


def test_per_topic_counts_follow_steps_and_decimation(logged):
    _, _, _, messages, _, _ = logged
    steps = round(STOP / DT)
    expected = steps / DECIMATION
    n = len(by_topic(messages, "/state"))
    assert abs(n - expected) <= 1, f"/state: {n} messages for {steps} steps at decimation {DECIMATION}"
    # the 3D view's topics, /scene and the transforms it needs, go at log.scene_rate
    for topic in ("/scene", "/tf"):
        n = len(by_topic(messages, topic))
        assert abs(n - STOP * SCENE_RATE) <= 1, f"{topic}: {n} messages in {STOP} s at {SCENE_RATE} Hz"


def test_log_times_increase_and_equal_epoch_plus_simulation_time(logged):
    _, _, _, messages, _, _ = logged
    epoch_ns = int(EPOCH * 1e9)
    for topic in ("/state", "/tf", "/scene"):
        times = np.array([m.log_time for _, m in by_topic(messages, topic)], dtype=np.int64)
        assert np.all(np.diff(times) > 0), f"{topic}: log times do not increase"
        sim = (times - epoch_ns) * 1e-9
        assert sim.min() >= -1e-9 and sim.max() <= STOP + 1e-9, f"{topic}: times {sim.min()}..{sim.max()} s"
        # every logged instant is a communication point
        k = np.round(sim / DT)
        assert np.max(np.abs(sim - k * DT)) < 1e-6, f"{topic}: log times off the 1 ms grid"
    state = by_topic(messages, "/state")
    decoded = [decode(s, m) for s, m in state]
    for msg, (_, m) in zip(decoded, state, strict=True):
        assert abs((m.log_time - epoch_ns) * 1e-9 - msg.time) < 1e-6, f"log time {m.log_time} vs state time {msg.time}"


def test_state_tensions_equal_the_fmu_outputs_bit_for_bit(logged, names):
    data, _, _, messages, _, _ = logged
    t = data["time"]
    checked = 0
    for s, m in by_topic(messages, "/state"):
        msg = decode(s, m)
        i = int(np.argmin(np.abs(t - msg.time)))
        assert abs(t[i] - msg.time) < 1e-9, f"/state at t = {msg.time} is not a communication point"
        expect = [data[n][i] for n in names.tensions]
        assert list(msg.tension) == expect, f"t = {msg.time}: /state tensions {list(msg.tension)} != outputs {expect}"
        checked += 1
    assert checked > 100


def test_metadata_holds_the_parameters(logged, robot_fmu):
    from fmpy import read_model_description

    _, _, _, _, metadata, _ = logged
    merged = {k: v for md in metadata.values() for k, v in md.items()}
    for name in ("spreader.mass", "effector.mass", "log.decimation", "anchor.rotator[1].x", "control.phi"):
        assert name in merged, f"metadata has no {name}; keys: {sorted(merged)[:20]}..."
    assert float(merged["spreader.mass"]) == 100.0
    assert float(merged["effector.mass"]) == 500.0
    assert float(merged["log.decimation"]) == DECIMATION
    assert merged.get("guid") == read_model_description(str(robot_fmu)).guid, f"metadata guid {merged.get('guid')!r}"


_classes = {}


def decode(schema, message):
    """Decode a protobuf message with the FileDescriptorSet stored in its schema record."""
    assert schema.encoding == "protobuf", f"/state schema encoding {schema.encoding!r}"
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


def test_log_off_writes_no_file(robot_fmu, names, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    host.simulate(robot_fmu, 0.01, host.heave_input(names, 0.01), start_values={"log.enabled": False})
    assert list(Path(tmp_path).glob("*.mcap")) == []
