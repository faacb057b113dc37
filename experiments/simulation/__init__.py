"""The sequential game played with exact Dubins trajectories, and Monte Carlo studies of it."""
