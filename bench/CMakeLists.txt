# Benchmarks are scripts run by hand (bench/*.sh); nothing is built here yet.
