"""hibre's Python tools: replay, verify, plot and video of run logs.

They read logs with the `lcm` package's EventLog and decode them with the
Python types lcm-gen generates from lcmtypes/ (build/lcmtypes/python)."""
