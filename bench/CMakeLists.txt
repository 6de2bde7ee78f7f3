# Benchmarks (Google Benchmark targets); run with scripts/bench.sh.
