#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CTest entry of tests/canary/published_rows.py: the committed data sets' canary rows re-run
# at this revision and compared exactly with the committed rows (issue 15).
exec python3 "$(dirname "$0")/published_rows.py" "$@"
