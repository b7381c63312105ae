# kerf_diff: planned against logged paths.
