# Benchmarks arrive with the performance issue; nothing to build yet.
