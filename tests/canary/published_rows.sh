#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CTest entry of tests/canary/published_rows.py: the committed data sets' canary rows re-run
# at this revision and compared exactly with the committed rows (issue 15); TABLES.md's in
# published_tables.sh (it builds a data set: about a minute).
exec python3 "$(dirname "$0")/published_rows.py" "$1" --skip tables
