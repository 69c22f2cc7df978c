"""Analysis: gait metrics, statistics and plots of what the simulated robot did."""
