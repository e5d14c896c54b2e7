#!/usr/bin/python3
"""Why CSPM diverges at a free side: the eigenvalues of linearised elastic Standard SPH.

With positions fixed and an elastic material the semi-discrete Standard SPH equations are linear,

    du/dt = D sigma,   dsigma/dt = C G u,

D the discrete stress divergence (per node), G the discrete velocity gradient, C Hooke's law
(plane strain). Their eigenvalues lambda come in pairs +-sqrt(mu), mu an eigenvalue of D C G: the
scheme is stable only if every mu is real and <= 0 (oscillation, no growth). The symmetric form
(Eq. (4.37)) with the plain gradient (Eq. (4.18)) makes D the negative adjoint of G in the mass
inner product, so D C G is negative semi-definite. CSPM (Section 4.6: grad~W = grad W . L_i, the
difference form (1/rho_i) sum_j V_j (sigma_j - sigma_i) grad~W_ij) breaks that symmetry at a free
side, where L_i corrects a support cut in half.

This builds D and G from their pair sums, independently of spsph's kernels (numpy, the cubic spline
written out), on a lattice with the strain-localisation sample's conditions (cases/
strain_localisation*.toml: base fixed, top u_y and sigma_xy held, free side(s) with zero traction,
or the symmetry side), and prints the largest growth rate Re(lambda) in units of c_bar / dx
(c_bar = sqrt(E / rho)), for the plain form and the three CSPM variants.

What it shows (2026-12-21; h = dx, nu = 0.3, face nodes at half volume as spsph's node-centred
blocks):
- Free on all sides with nothing held and all volumes equal (the same operators, not an option of
  this tool): the plain form has no growing mode (max
  Re(lambda) 1e-15); CSPM both grows at 1.08 c_bar / dx, CSPM divergence only at 0.74, the
  corrected gradient only at 0.012. The fastest mode is an odd-even pattern of u_x along the free
  side, decaying by 0.18 per column inward, with zero frequency (a negative stiffness, not a
  flutter).
- With the sample's conditions (9 x 25 nodes): plain 0.017, CSPM both 0.123, divergence only 0.088,
  gradient only 0.028 c_bar / dx. At the sample's 41 x 81 nodes (scipy's ARPACK on the sparse
  form, not in this tool): CSPM both 0.145, again with zero frequency.
- spsph's elastic sample with CSPM (tests/data/cases/cspm_free_side_elastic.toml, 9 x 25 nodes)
  grows at 0.118 c_bar / dx (1880 1/s) and diverges at 6.6 ms; the 41 x 81 sample at about 0.15
  (2500 1/s), diverging at 6.4 ms. The rate does not depend on the pull speed (0.5, 0.05, 0.005
  m/s), as a linear instability's must not. `tools/validate_all.py`'s study cspm_free_side asserts
  the 9 x 25 rate within 10 % of this tool's.
- The face nodes' half volumes matter: with all volumes equal the held-traction sample gives 0.029,
  and this model did not reproduce spsph's one-step result until they were put in.

    tools/cspm_modes.py                   the table
    tools/cspm_modes.py --nx 9 --ny 25    lattice size (nodes); the unstable mode lives on the free side
"""

import argparse

import numpy as np


def cubic_spline_dwdr(r, h, dim):
    """dW/dr of the cubic spline (Monaghan & Lattanzio 1985), support 2h."""
    q = r / h
    norm = {1: 2.0 / (3.0 * h), 2: 10.0 / (7.0 * np.pi * h * h)}[dim]
    d = np.where(q < 1, -3.0 * q + 2.25 * q * q, np.where(q < 2, -0.75 * (2.0 - q) ** 2, 0.0))
    return norm * d / h


def operators(x, volume, h, cspm_gradient, cspm_divergence, rho=1.0):
    """G (velocity -> velocity gradient, n*dim -> n*dim*dim) and D (stress -> acceleration)."""
    n, dim = x.shape
    xij = x[:, None, :] - x[None, :, :]
    r = np.linalg.norm(xij, axis=2)
    safe = np.where(r > 0, r, 1.0)
    dw = np.where((r > 0)[..., None], (cubic_spline_dwdr(r, h, dim) / safe)[..., None] * xij, 0.0)
    moment = np.einsum("j,ija,ijb->iab", volume, -xij, dw)  # sum_j V_j x_ji (x) grad W_ij, Eq. (4.78)
    dwc = np.einsum("ijc,icb->ijb", dw, np.linalg.inv(moment))  # grad~W = grad W . L_i, Eq. (4.79)
    diag = np.arange(n)
    G = np.zeros((n, dim, dim, n, dim))
    grad_w = dwc if cspm_gradient else dw
    D = np.zeros((n, dim, n, dim, dim))
    for a in range(dim):
        for b in range(dim):
            pair = volume[None, :] * grad_w[:, :, b]  # (grad u)_ab += V_j (u_j - u_i)_a dW_b
            G[:, a, b, :, a] += pair
            G[diag, a, b, diag, a] -= pair.sum(1)
            if cspm_divergence:  # (1/rho_i) sum_j V_j (sigma_j - sigma_i)_ab dW~_b
                pair = volume[None, :] * dwc[:, :, b] / rho
                D[:, a, :, a, b] += pair
                D[diag, a, diag, a, b] -= pair.sum(1)
            else:  # sum_j m_j (sigma_i / rho_i^2 + sigma_j / rho_j^2)_ab dW_b, Eq. (4.37)
                pair = volume[None, :] * rho * dw[:, :, b] / rho**2
                D[:, a, :, a, b] += pair
                D[diag, a, diag, a, b] += pair.sum(1)
    return G.reshape(n * dim * dim, n * dim), D.reshape(n * dim, n * dim * dim)


def plane_strain_hooke(E, nu):
    lam, mu = E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
    C = np.zeros((2, 2, 2, 2))
    for a, b, c, d in np.ndindex(2, 2, 2, 2):
        C[a, b, c, d] = lam * (a == b) * (c == d) + mu * ((a == c) * (b == d) + (a == d) * (b == c))
    return C.reshape(4, 4)


def sample_constraints(x, nx, ny, left):
    """Held degrees of freedom (velocity: 2 per node, stress: 4 per node as xx, xy, yx, yy) of the
    strain-localisation sample: base u = 0; top u_y and sigma_xy held (the pull is a constant
    velocity, so its perturbation is zero); right side free, sigma.n = 0 (zero_traction x, y); left
    side the symmetry plane (u_x = 0, sigma_xy = 0) or free like the right."""
    n = len(x)
    held_u = np.zeros((n, 2), bool)
    held_s = np.zeros((n, 2, 2), bool)
    for i, (px, py) in enumerate(x):
        if py == 0:
            held_u[i, :] = True
        if py == ny - 1:
            held_u[i, 1] = True
            held_s[i, 0, 1] = held_s[i, 1, 0] = True
        if px == nx - 1 or (px == 0 and left == "free"):
            held_s[i, 0, :] = True
            held_s[i, :, 0] = True  # sigma_xx, sigma_xy (= sigma_yx)
        if px == 0 and left == "symmetry":
            held_u[i, 0] = True
            held_s[i, 0, 1] = held_s[i, 1, 0] = True
    return held_u.ravel(), held_s.ravel()


def lattice_volumes(x, nx, ny, face_fractions=True):
    """Node volumes of a node-centred block (dx = 1): with face_fractions (spsph's default,
    block.face_volume_fractions), 1/2 on the faces and 1/4 at the corners."""
    v = np.ones(len(x))
    if face_fractions:
        v *= np.where((x[:, 0] == 0) | (x[:, 0] == nx - 1), 0.5, 1.0)
        v *= np.where((x[:, 1] == 0) | (x[:, 1] == ny - 1), 0.5, 1.0)
    return v


def largest_growth(nx, ny, h_over_dx, cspm_gradient, cspm_divergence, left="symmetry", nu=0.3, face_fractions=True):
    """The largest Re(lambda) [c_bar / dx] and the number of growing modes, on an nx x ny lattice
    (dx = 1, E = rho = 1, so c_bar = 1), with the sample's conditions."""
    X, Y = np.meshgrid(np.arange(float(nx)), np.arange(float(ny)))
    x = np.c_[X.ravel(), Y.ravel()]
    n = len(x)
    G, D = operators(x, lattice_volumes(x, nx, ny, face_fractions), h_over_dx, cspm_gradient, cspm_divergence)
    A = np.block([[np.zeros((2 * n, 2 * n)), D],
                  [np.kron(np.eye(n), plane_strain_hooke(1.0, nu)) @ G, np.zeros((4 * n, 4 * n))]])
    held_u, held_s = sample_constraints(x, nx, ny, left)
    free = ~np.concatenate([held_u, held_s])
    lam = np.linalg.eigvals(A[np.ix_(free, free)])
    return lam.real.max(), int((lam.real > 1e-8).sum())


VARIANTS = [  # (label, corrected velocity gradient, corrected difference-form divergence)
    ("plain (Eqs. (4.18), (4.37))", False, False),
    ("CSPM both (method.cspm = true)", True, True),
    ("CSPM divergence only", False, True),
    ("CSPM velocity gradient only", True, False),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--nx", type=int, default=9)
    ap.add_argument("--ny", type=int, default=25)
    ap.add_argument("--h-over-dx", type=float, default=1.0)
    ap.add_argument("--left", choices=("symmetry", "free"), default="symmetry")
    args = ap.parse_args()
    print("%d x %d nodes, h = %g dx, left side %s; growth rate in c_bar / dx:" % (args.nx, args.ny, args.h_over_dx,
                                                                                 args.left))
    for label, cg, cd in VARIANTS:
        rate, count = largest_growth(args.nx, args.ny, args.h_over_dx, cg, cd, args.left)
        print("  %-32s max Re(lambda) = %.4g  (%d growing modes)" % (label, rate, count))


if __name__ == "__main__":
    main()
