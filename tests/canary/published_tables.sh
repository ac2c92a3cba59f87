#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CTest entry of tests/canary/published_rows.py for experiments/TABLES.md: the Permutahedron
# data set built by make_datasets and run by `sliverkit tables`, its rows compared with the
# committed ones, run times aside (issue 15).
exec python3 "$(dirname "$0")/published_rows.py" "$1" --only tables
