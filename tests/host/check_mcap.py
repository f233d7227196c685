"""Reads a step log with the PyPI `mcap` package and checks topics, schemas, log times and
metadata (issue 4). Usage: python check_mcap.py FILE.mcap [STATE_MESSAGES]

Needs `mcap` (and `lz4` for the LZ4 chunks the logger writes)."""

import sys
from collections import Counter

from mcap.reader import make_reader

SCHEMAS = {
    "/state": "cablerobot.State",
    "/tf": "foxglove.FrameTransforms",
    "/scene": "foxglove.SceneUpdate",
    "/log": "foxglove.Log",
}


def main(path, expected_states=None):
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None, "no summary section"
        for channel in summary.channels.values():
            schema = summary.schemas[channel.schema_id]
            assert schema.name == SCHEMAS[channel.topic], (channel.topic, schema.name)
            assert channel.message_encoding == "protobuf", channel.topic
        counts = Counter()
        last = {}
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            topic = channel.topic
            counts[topic] += 1
            assert message.log_time > 0, topic
            assert message.log_time > last.get(topic, 0), (topic, message.log_time)
            last[topic] = message.log_time
        stats = summary.statistics
        assert sum(counts.values()) == stats.message_count
        if expected_states is not None:
            assert counts["/state"] == expected_states, (counts["/state"], expected_states)
        records = [m for m in reader.iter_metadata() if m.name == "two-stage-cable-robot"]
        assert len(records) == 1, len(records)
        for key in ("guid", "crate_version", "instance_name"):
            assert key in records[0].metadata, key
        names = [a.name for a in reader.iter_attachments()]
        assert names == ["modelDescription.xml"], names
    print(f"messages by topic: {dict(counts)}")
    print("ok")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else None)
