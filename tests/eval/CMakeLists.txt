# eval tests (added below)
