#!/usr/bin/env python3
"""Probe (not part of the classifier): can a reservoir computer (echo state network) give
the largest Lyapunov exponent of Lorenz-96 from some of its coordinates, where the
divergence of nearest neighbours cannot (docs/classify.md, the "no" rows)?

Method of Pathak et al., Chaos 27, 121102 (2017): a sparse random reservoir
r' = tanh(A r + W_in u) driven by the observed, standardized columns u; a ridge readout
u(t+1) ~ W_out [r, r^2 on every other node]; then the reservoir run free (u := W_out ...),
its largest exponent from a tangent vector carried by the free run's Jacobian. Each
setting is judged by its forecast (mean time until the normalized error exceeds 0.5) and by
whether the free run keeps the data's spread ("auto std" ~ 1) instead of collapsing.

    /usr/bin/python3 docs/validation/probes/reservoir_l96.py --n 10 --columns 0,1,2,3,4,5,6,7,8,9 --nodes 500
    /usr/bin/python3 docs/validation/probes/reservoir_l96.py --n 10 --columns 0,3,6 --nodes 1500 --quick

Benettin's exponent of the equations (N = 10, F = 8): 1.213 per time unit
(build/bench/classify_references). Result: docs/classify.md.
"""
import argparse
import time

import numpy as np


def lorenz96(n, points, dt=0.05, forcing=8.0, substeps=10, transient=1000, seed=1):
    rng = np.random.default_rng(seed)
    x = forcing + 0.01 * rng.standard_normal(n)
    h = dt / substeps

    def f(y):
        return (np.roll(y, -1) - np.roll(y, 2)) * np.roll(y, 1) - y + forcing

    out = np.empty((points, n))
    for i in range(transient + points):
        for _ in range(substeps):
            k1 = f(x)
            k2 = f(x + h / 2 * k1)
            k3 = f(x + h / 2 * k2)
            k4 = f(x + h * k3)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if i >= transient:
            out[i - transient] = x
    return out


class Sparse:
    """A sparse square matrix as (row, column, value) triples; y = m @ x by bincount."""

    def __init__(self, n, rows, cols, vals):
        self.n, self.rows, self.cols, self.vals = n, rows, cols, vals

    def __matmul__(self, x):
        return np.bincount(self.rows, weights=self.vals * x[self.cols], minlength=self.n)


def spectral_radius(m, rng, steps=3000):
    """|largest eigenvalue| as the mean growth of a vector under m (power iteration)."""
    x = rng.standard_normal(m.n)
    growth = []
    for i in range(steps):
        x = m @ x
        norm = np.linalg.norm(x)
        x /= norm
        if i >= steps // 2:
            growth.append(np.log(norm))
    return float(np.exp(np.mean(growth)))


def reservoir(nodes, inputs, rho, sigma, seed, degree=3):
    rng = np.random.default_rng(seed)
    links = nodes * degree
    a = Sparse(nodes, rng.integers(0, nodes, links), rng.integers(0, nodes, links), rng.uniform(-1, 1, links))
    a.vals = a.vals * (rho / spectral_radius(a, rng))
    w_in = np.zeros((nodes, inputs))
    w_in[np.arange(nodes), rng.integers(0, inputs, nodes)] = rng.uniform(-sigma, sigma, nodes)
    return a, w_in


def features(r):
    f = r.copy()
    f[1::2] = r[1::2] ** 2
    return f


def drive(u, a, w_in):
    states = np.empty((len(u), a.n))
    r = np.zeros(a.n)
    for t in range(len(u)):
        r = np.tanh(a @ r + w_in @ u[t])
        states[t] = r
    return states


def free_run(r, a, w_in, w_out, steps):
    out = np.empty((steps, w_out.shape[0]))
    for t in range(steps):
        v = w_out @ features(r)
        out[t] = v
        r = np.tanh(a @ r + w_in @ v)
    return out


def largest_exponent(r, a, w_in, w_out, steps, dt):
    q = np.random.default_rng(0).standard_normal(len(r))
    q /= np.linalg.norm(q)
    total, count = 0.0, 0
    for t in range(steps):
        r_next = np.tanh(a @ r + w_in @ (w_out @ features(r)))
        d = np.ones(len(r))
        d[1::2] = 2 * r[1::2]
        q = (1 - r_next ** 2) * (a @ q + w_in @ (w_out @ (d * q)))
        norm = np.linalg.norm(q)
        if t > steps // 10:
            total += np.log(norm)
            count += 1
        q /= norm
        r = r_next
    return total / count / dt


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--n", type=int, default=10)
    p.add_argument("--columns", default="0,3,6")
    p.add_argument("--points", type=int, default=20000)
    p.add_argument("--nodes", type=int, default=500)
    p.add_argument("--quick", action="store_true", help="four settings, two seeds each, instead of the grid")
    args = p.parse_args()
    dt = 0.05
    cols = [int(c) for c in args.columns.split(",")]
    u = lorenz96(args.n, args.points, dt)[:, cols]
    u = (u - u.mean(0)) / u.std(0)
    train = int(0.8 * args.points)
    if args.quick:
        grid = [(rho, sigma, beta, seed) for rho, sigma, beta in
                [(0.4, 1.0, 1e-4), (0.8, 1.0, 1e-4), (0.8, 2.0, 1e-4), (0.4, 2.0, 1e-5)] for seed in (1, 2)]
    else:
        grid = [(rho, sigma, beta, 1) for rho in (0.1, 0.4, 0.8, 1.1) for sigma in (0.1, 0.5, 1.0)
                for beta in (1e-6, 1e-4)]
    print(f"Lorenz-96 N = {args.n}, columns {cols}, {args.points} points, {args.nodes} nodes")
    for rho, sigma, beta, seed in grid:
        t0 = time.time()
        a, w_in = reservoir(args.nodes, len(cols), rho, sigma, seed)
        states = drive(u, a, w_in)  # states[t] has seen u[t] and predicts u[t + 1]
        x = np.array([features(r) for r in states[200:train - 1]])
        w_out = np.linalg.solve(x.T @ x + beta * np.eye(x.shape[1]), x.T @ u[201:train]).T
        valid = []
        for s in range(train + 100, args.points - 200, 150):
            err = np.sqrt(((free_run(states[s], a, w_in, w_out, 150) - u[s + 1:s + 151]) ** 2).mean(1))
            valid.append(np.argmax(err > 0.5) if (err > 0.5).any() else 150)
        lam = largest_exponent(states[train], a, w_in, w_out, 5000, dt)
        spread = free_run(states[train], a, w_in, w_out, 3000)[-2000:].std(0).mean()
        print(f"rho {rho} sigma {sigma} beta {beta} seed {seed}: forecast {np.mean(valid) * dt:.2f} time units, "
              f"exponent {lam:.3f}, free-run std {spread:.2f} ({time.time() - t0:.0f} s)", flush=True)


if __name__ == "__main__":
    main()
