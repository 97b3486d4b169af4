"""Reads an MCAP file with the `mcap` package from PyPI and prints, as JSON,
each channel's schema name and encodings and its message count, plus the
total: what host/trace/tests/python_reader.rs compares with the Rust reader.

Usage: python read_mcap.py FILE
"""

import json
import sys

from mcap.reader import make_reader


def main() -> None:
    channels = {}
    total = 0
    with open(sys.argv[1], "rb") as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages():
            json.loads(message.data)  # every message is JSON
            entry = channels.setdefault(
                channel.topic,
                {
                    "schema": schema.name if schema else "",
                    "schema_encoding": schema.encoding if schema else "",
                    "message_encoding": channel.message_encoding,
                    "messages": 0,
                },
            )
            entry["messages"] += 1
            total += 1
        summary = reader.get_summary()
        stats = summary.statistics if summary else None
    print(
        json.dumps(
            {
                "channels": channels,
                "messages": total,
                "summary_messages": stats.message_count if stats else None,
            },
            sort_keys=True,
        )
    )


if __name__ == "__main__":
    main()
