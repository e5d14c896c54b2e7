#!/usr/bin/python3
"""Reference stress histories of one material point driven along prescribed velocity gradients.

Written separately from the C++ code (numpy, full 3x3 tensors, from the thesis's equations, not
from core/materials or kernels/): plane strain, the velocity gradient L = du/dx constant in time,
the stress integrated by the continuum rate law

    sigma_dot = C : D + W sigma - sigma W           Jaumann, W = (L - L^T) / 2, D = (L + L^T) / 2
                - lambda_dot (9 K sin(psi) I + G s / sqrt(J2))       Drucker-Prager, Eq. (3.35)
    lambda_dot = (3 alpha K tr D + G s : D / sqrt(J2)) / (27 alpha K sin(psi) + G)      Eq. (3.36)

(with the errata of the thesis fixed: the K in (3.36), G s / sqrt(J2) in (3.35)), acting on the
yield surface f = sqrt(J2) + alpha I1 - k_c = 0 (Eqs. (3.25)-(3.26)) under loading, lambda_dot > 0,
and the stress returned to the cone after each sub-step (tension cracking then scaling back,
Eqs. (4.52)-(4.60)). The equivalent plastic strain rate is lambda_dot / sqrt(3) (Eq. (3.28) with its
squares restored, for the deviatoric flow direction s / (2 sqrt(J2))).

Each path is integrated with Heun (second-order Runge-Kutta) sub-steps far smaller than the solver's step (a
different scheme from the solver's RK4); the script checks that halving the sub-step changes the
result by less than 1e-5 of the stress scale (1e-9 to 1e-12 on the paths without a yield onset
at an angle: the elastic-plastic kink is where the error stays first-order), far below the tests'
tolerance. It writes tests/data/material_point_paths.csv, read by TestMaterialPointPaths.cpp:

    path,NAME,E,nu,c,phi_deg,psi_deg,Lxx,Lxy,Lyx,Lyy,s0xx,s0yy,s0xy,s0zz,dt,steps
    ref,NAME,step,sxx,syy,sxy,szz,eps_p

Run: /usr/bin/python3 tests/reference/material_point_paths.py (about a minute; Debian python3-numpy).
"""

import math
import os
import sys

import numpy as np

SUBSTEPS = 100  # Heun sub-steps per solver step
SAMPLES = 8  # reference rows per path (and the end)


def cone(c, phi):
    t = math.tan(phi)
    root = math.sqrt(9 + 12 * t * t)
    return t / root, 3 * c / root  # alpha_phi, k_c  (Eq. (3.26))


I3 = np.eye(3)


def deviator(s):
    return s - (s[0, 0] + s[1, 1] + s[2, 2]) / 3 * I3


def sqrt_j2(s):
    d = deviator(s)
    return math.sqrt(0.5 * float((d * d).sum()))


def rate(sigma, L, mat):
    """sigma_dot and the equivalent plastic strain rate at stress sigma."""
    E, nu, c, phi, psi = mat
    G = E / (2 * (1 + nu))
    K = E / (3 * (1 - 2 * nu))
    lam = K - 2 * G / 3
    D = 0.5 * (L + L.T)
    W = 0.5 * (L - L.T)
    sdot = 2 * G * D + lam * np.trace(D) * I3 + W @ sigma - sigma @ W
    if phi == 0 and c == 0:
        return sdot, 0.0
    alpha, kc = cone(c, phi)
    s = deviator(sigma)
    q = sqrt_j2(sigma)
    i1 = np.trace(sigma)
    f = q + alpha * i1 - kc
    scale = q + alpha * abs(i1) + kc
    if f < -1e-8 * scale or q == 0:
        return sdot, 0.0
    num = 3 * alpha * K * np.trace(D) + (G / q) * float((s * D).sum())
    if num <= 0:
        return sdot, 0.0
    lam_dot = num / (27 * alpha * K * math.sin(psi) + G)
    sdot = sdot - lam_dot * (9 * K * math.sin(psi) * I3 + (G / q) * s)
    return sdot, lam_dot / math.sqrt(3)


def return_to_cone(sigma, mat):
    E, nu, c, phi, psi = mat
    if phi == 0 and c == 0:
        return sigma
    alpha, kc = cone(c, phi)
    i1 = np.trace(sigma)
    if alpha > 0 and -alpha * i1 + kc < 0:  # beyond the apex: shift the normal stresses, (4.52)-(4.54)
        sigma = sigma - (i1 - kc / alpha) / 3 * I3
    q = sqrt_j2(sigma)
    radius = -alpha * np.trace(sigma) + kc
    if radius < q and q > 0:  # scale the deviator back, (4.55)-(4.60)
        p = np.trace(sigma) / 3
        sigma = max(radius, 0.0) / q * deviator(sigma) + p * I3
    return sigma


def integrate(path, substeps):
    mat = (path["E"], path["nu"], path["c"], math.radians(path["phi_deg"]), math.radians(path["psi_deg"]))
    L = np.zeros((3, 3))
    L[0, 0], L[0, 1], L[1, 0], L[1, 1] = path["L"]
    s0 = path["s0"]
    sigma = np.array([[s0[0], s0[2], 0], [s0[2], s0[1], 0], [0, 0, s0[3]]], dtype=float)
    eps_p = 0.0
    h = path["dt"] / substeps
    rows = []
    every = max(1, path["steps"] // SAMPLES)
    for step in range(path["steps"] + 1):
        if step % every == 0 or step == path["steps"]:
            rows.append((step, sigma[0, 0], sigma[1, 1], sigma[0, 1], sigma[2, 2], eps_p))
        if step == path["steps"]:
            break
        for _ in range(substeps):  # Heun's method, the return after each of its two stages
            k1, e1 = rate(sigma, L, mat)
            k2, e2 = rate(return_to_cone(sigma + h * k1, mat), L, mat)
            sigma = return_to_cone(sigma + 0.5 * h * (k1 + k2), mat)
            sigma = 0.5 * (sigma + sigma.T)
            eps_p += 0.5 * h * (e1 + e2)
    return rows


# Soil of the cohesive collapse's kind (Section 5.5.1) under a 20 kPa isotropic confinement; strain
# rates such that each path reaches 1-2 % strain in 200 solver steps of 1e-4 s (yield near 0.3 %).
SOIL = dict(E=1.0e7, nu=0.3, c=5000.0, phi_deg=25.0)
P0 = -20000.0
PATHS = [
    # A rigid rotation by 1 rad of a pre-stressed body: the stress must rotate with it (analytic:
    # R sigma_0 R^T); elastic material, and Drucker-Prager (the spin alone makes no plastic flow).
    dict(name="rotation_elastic", E=1.0e7, nu=0.3, c=0.0, phi_deg=0.0, psi_deg=0.0,
         L=(0.0, -50.0, 50.0, 0.0), s0=(-30000.0, -10000.0, 6000.0, -16000.0), dt=1e-4, steps=200),
    dict(name="rotation_drucker_prager", psi_deg=0.0, L=(0.0, -50.0, 50.0, 0.0),
         s0=(-30000.0, -10000.0, 6000.0, -16000.0), dt=1e-4, steps=200, **SOIL),
    # Plane-strain biaxial compression: shortening in y, extension in x, from isotropic 20 kPa.
    dict(name="biaxial_psi0", psi_deg=0.0, L=(0.25, 0.0, 0.0, -0.5), s0=(P0, P0, 0.0, P0), dt=1e-4, steps=200,
         **SOIL),
    dict(name="biaxial_psi10", psi_deg=10.0, L=(0.25, 0.0, 0.0, -0.5), s0=(P0, P0, 0.0, P0), dt=1e-4,
         steps=200, **SOIL),
    # Simple shear du_x/dy = 1 /s from isotropic 20 kPa: plastic flow with spin.
    dict(name="simple_shear_psi0", psi_deg=0.0, L=(0.0, 1.0, 0.0, 0.0), s0=(P0, P0, 0.0, P0), dt=1e-4,
         steps=200, **SOIL),
    dict(name="simple_shear_psi10", psi_deg=10.0, L=(0.0, 1.0, 0.0, 0.0), s0=(P0, P0, 0.0, P0), dt=1e-4,
         steps=200, **SOIL),
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = os.path.join(here, "..", "data", "material_point_paths.csv")
    lines = ["# Generated by tests/reference/material_point_paths.py; do not edit."]
    for p in PATHS:
        rows = integrate(p, SUBSTEPS)
        half = integrate(p, SUBSTEPS // 2)
        scale = max(abs(v) for r in rows for v in r[1:5])
        change = max(abs(a - b) for ra, rb in zip(rows, half) for a, b in zip(ra[1:5], rb[1:5])) / scale
        print(f"{p['name']}: final sxx {rows[-1][1]:.6g} syy {rows[-1][2]:.6g} sxy {rows[-1][3]:.6g} "
              f"szz {rows[-1][4]:.6g} eps_p {rows[-1][5]:.6g}; halving the sub-step changes it by {change:.2e}")
        if change > 1e-5:
            sys.exit(f"{p['name']}: reference not converged ({change:.2e})")
        L, s0 = p["L"], p["s0"]
        lines.append(",".join(["path", p["name"]] + [repr(float(v)) for v in
                                                     (p["E"], p["nu"], p["c"], p["phi_deg"], p["psi_deg"], *L, *s0,
                                                      p["dt"])] + [str(p["steps"])]))
        for r in rows:
            lines.append(",".join(["ref", p["name"], str(r[0])] + [repr(float(v)) for v in r[1:]]))
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", os.path.normpath(out))


if __name__ == "__main__":
    main()
