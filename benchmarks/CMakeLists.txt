# Google Benchmark programs; figures recorded in docs/performance.md
