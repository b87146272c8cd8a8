"""A robot's own logs: rosbag1 (`.bag`), rosbag2 (SQLite or MCAP storage) and CSV with named columns, read
into the time series of a run (`read_log(path).to_pandas()`) and summarised (`inspect_log`,
`wmrlab log inspect`).

Bags need the `logs` extra (`pip install 'wmrlab[logs]'`, the pure-Python `rosbags`); CSV needs nothing more.
"""

from wmrlab.logs.inspection import LogSummary, TopicInfo, inspect_log
from wmrlab.logs.reading import read_log
from wmrlab.logs.series import Gap, LogSeries, Outlier
from wmrlab.logs.topics import LogTopics

__all__ = ["Gap", "LogSeries", "LogSummary", "LogTopics", "Outlier", "TopicInfo", "inspect_log", "read_log"]
