#!/usr/bin/env python3
"""Kinematics and forward-dynamics reference fixtures from Pinocchio (issue 13).

Run with the Pinocchio venv's python (../shared/tools/pinocchio/setup.sh installs it):

  $PIN_ANCHOR/venv/bin/python tools/kinematics_reference.py [--n 20] [--seed 0] \
      [--out tests/fixtures/reference/kinematics] ROBOT.urdf ...

For each URDF: a fixed-base model (pin.buildModelFromUrdf), gravity (0, 0, -9.81), N seeded random states
and, per state, every URDF link's world placement, frame Jacobian and bias J'q', the centre of mass and its
Jacobian, the kinetic and potential energies, aba's qdd and the symmetrised mass matrix.  Writes
OUT/<urdf file stem>.json (the stem, not the robot name: ur5.urdf and ur5_payload.urdf are both "ur5").

Conventions (the README beside the fixtures repeats them):
  * q is one ANGLE per dof in chain order (continuous URDF joints, RevoluteUnbounded in Pinocchio with
    nq = 2, are mapped angle -> (cos, sin) internally, as ../shared/tools/pinocchio/ref_data.py does).
  * sampling, per state and in this order from numpy's default_rng(seed): q ~ U(-pi, pi)^nv,
    qd ~ U(-2, 2)^nv, tau ~ U(-20, 20)^nv (N m).
  * frames[link].position: world position of the link frame's origin; rotation: world <- link, row-major
    (rotation[r][c] = R[r, c]; the columns are the link axes in world coordinates).
  * frames[link].jacobian: 6 x nv, rows [vx, vy, vz, wx, wy, wz], the velocity of the link frame's origin
    and the link's angular velocity, both in world axes (getFrameJacobian, LOCAL_WORLD_ALIGNED, after
    computeJointJacobians and updateFramePlacements).
  * frames[link].bias: [6], J'q' = the classical acceleration of the link frame's origin (linear, then
    angular) in world axes at qdd = 0 (forwardKinematics(q, qd, 0), getFrameClassicalAcceleration,
    LOCAL_WORLD_ALIGNED).
  * com: [3] world; com_jacobian: 3 x nv (both null where the moving links have no mass, a URDF without
    <inertial>: no centre); kinetic_energy = 1/2 qd^T M qd; potential_energy =
    -sum_i m_i g^T c_i, zero at the root link's origin; qdd = aba(q, qd, tau); M = crba, symmetrised.
  * a joint whose column of M is exactly zero at every state moves no mass (a last link without <inertial>,
    as on Kinova's Gen3 lite): M is singular, aba has no solution, so qdd is null and the joint is listed in
    joints_moving_no_mass.  Any other singular M stops the script.
  * com, com_jacobian and potential_energy cover the MOVING bodies only: Pinocchio leaves the links rigidly
    attached to the root (listed as root_fixed_links, total root_fixed_mass) out of them; they are constant.
  * links on fixed joints are lumped into their moving parent by Pinocchio for the dynamics, but each keeps a
    BODY frame of its own, which is what frames[] reports.
"""
import argparse
import json
import os
import sys
import time
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

GRAVITY = np.array([0.0, 0.0, -9.81])
QD_MAX = 2.0       # rad/s
TAU_MAX = 20.0     # N m
FD_STEP = 1e-6     # central differences along q(t) = q + t qd (qdd = 0)

# Tolerances, on |error|_inf / max(1, |reference|_inf) per state (checks[...]["max_rel"]):
#  * exact identities (one quantity by two algorithms in double precision): the link placements vs the
#    URDF's joints composed by hand (rpy = Rz(y) Ry(p) Rx(r), then the joint's rotation about its axis),
#    qdd by aba vs a linear solve with crba's M, T vs 1/2 qd^T M qd, V vs -sum m g^T c, com vs the URDF's
#    link masses.  They agree to ~eps (2e-16) times the conditioning; cond(M) of these arms is at most ~1e3 at the sampled states, so
#    1e-11 leaves a margin of ~50 and is two orders below the 1e-9 the tests ask of tvdyn.
#  * central differences with h = 1e-6 along q(t) = q + t qd: the truncation error is h^2/6 |d3x/dt3|
#    ~ 1e-11 (x = J qd, |d3x/dt3| ~ |qd|^4 L ~ 20 for |qd| <= 2, lengths ~1 m) and the rounding error is
#    eps |x| / h ~ 2e-16 * 5 / 1e-6 = 1e-9 (|J qd| <= ~5 m/s here), so a correct derivative differs by
#    ~1e-10..1e-9; a wrong one (a missing term, the wrong point or axes) by O(|qd|^2 L) ~ 1.  1e-7 separates
#    the two with a margin of ~100 below and ~1e6 above.
TOL_EXACT = 1e-11
TOL_FD = 1e-7


def urdf_links_and_masses(path):
    """Every <link> of the URDF in the file's order (direct children of <robot> only: <transmission> and
    <gazebo> blocks also contain <joint>/<link>-named elements), and each link's mass and CoM (link frame)."""
    root = ET.parse(path).getroot()
    links, inertial = [], {}
    for link in root.findall("link"):
        name = link.get("name")
        links.append(name)
        ine = link.find("inertial")
        if ine is not None and ine.find("mass") is not None:
            m = float(ine.find("mass").get("value"))
            org = ine.find("origin")
            c = np.array([float(x) for x in org.get("xyz", "0 0 0").split()]) if org is not None else np.zeros(3)
            inertial[name] = (m, c)
    child_joint_type = {j.find("child").get("link"): j.get("type") for j in root.findall("joint")}
    return root, links, inertial, child_joint_type


def urdf_chain_fk(xml_root, qmap):
    """World placement {link: (p, R)} of every link, composed from the URDF's <joint> elements directly
    (origin xyz/rpy, then the joint's motion about/along its axis), without Pinocchio.  qmap: joint -> value."""
    def vec(el, attr, default):
        return np.array([float(x) for x in el.get(attr, default).split()]) if el is not None else \
            np.array([float(x) for x in default.split()])

    def rot(axis, a):                          # Rodrigues
        k = axis / np.linalg.norm(axis)
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K

    parent_of = {}
    for j in xml_root.findall("joint"):
        org = j.find("origin")
        r, p, y = vec(org, "rpy", "0 0 0")
        Rrpy = rot(np.array([0., 0, 1]), y) @ rot(np.array([0., 1, 0]), p) @ rot(np.array([1., 0, 0]), r)
        parent_of[j.find("child").get("link")] = (j.find("parent").get("link"), vec(org, "xyz", "0 0 0"), Rrpy,
                                                   j.get("type"), vec(j.find("axis"), "xyz", "1 0 0"), j.get("name"))
    out = {}

    def place(link):
        if link not in out:
            if link not in parent_of:
                out[link] = (np.zeros(3), np.eye(3))
            else:
                parent, xyz, Rrpy, typ, axis, name = parent_of[link]
                pp, Rp = place(parent)
                p, R = pp + Rp @ xyz, Rp @ Rrpy
                if typ in ("revolute", "continuous"):
                    R = R @ rot(axis, qmap[name])
                elif typ == "prismatic":
                    p = p + R @ (axis / np.linalg.norm(axis)) * qmap[name]
                elif typ != "fixed":
                    raise SystemExit("joint %s: type %s not handled by the independent FK check" % (name, typ))
                out[link] = (p, R)
        return out[link]

    for link in (l.get("name") for l in xml_root.findall("link")):
        place(link)
    return out


def build_model(path, xml_root):
    """pin.buildModelFromUrdf.  urdfdom ignores unknown elements such as tvdyn's <time_varying/>; if some
    urdfdom did not, strip them and parse the rest (and say so)."""
    try:
        return pin.buildModelFromUrdf(path), False
    except Exception as e:  # noqa: BLE001 -- report and retry without tvdyn's annotations
        tv = [(link, el) for link in xml_root.findall("link") for el in link.findall("time_varying")]
        if not tv:
            raise
        print("  %s: urdfdom rejected it (%s); retrying without %d <time_varying> element(s)" % (path, e, len(tv)))
        for link, el in tv:
            link.remove(el)
        return pin.buildModelFromXML(ET.tostring(xml_root, encoding="unicode")), True


def angles_to_q(model, th):
    q = np.zeros(model.nq)
    for j in model.joints[1:]:
        iq, iv = j.idx_q, j.idx_v
        if j.nq == j.nv:
            q[iq:iq + j.nq] = th[iv:iv + j.nv]
        elif j.nq == 2 and j.nv == 1:           # RevoluteUnbounded (URDF 'continuous')
            q[iq], q[iq + 1] = np.cos(th[iv]), np.sin(th[iv])
        else:
            raise SystemExit("unsupported joint %s" % j.shortname())
    return q


def sym(M):
    return np.triu(M) + np.triu(M, 1).T        # crba fills the upper triangle only


def frame_quantities(model, data, q, fids):
    """{fid: (position, rotation, jacobian)} at q."""
    pin.computeJointJacobians(model, data, q)   # also runs the placement pass of forwardKinematics
    pin.updateFramePlacements(model, data)
    return {f: (data.oMf[f].translation.copy(), data.oMf[f].rotation.copy(),
                pin.getFrameJacobian(model, data, f, pin.LOCAL_WORLD_ALIGNED).copy()) for f in fids}


def run(path, n, seed, outdir):
    stem = os.path.splitext(os.path.basename(path))[0]
    xml_root, links, urdf_inertial, child_joint_type = urdf_links_and_masses(path)
    model, stripped = build_model(path, xml_root)
    model.gravity.linear = GRAVITY.copy()
    data = model.createData()
    nv = model.nv
    if not all(model.parents[i] == i - 1 for i in range(1, model.njoints)):
        raise SystemExit("%s: not a serial chain" % path)
    if any(model.joints[i].nv != 1 for i in range(1, model.njoints)):
        raise SystemExit("%s: a joint with nv != 1" % path)

    # one BODY frame per URDF link, found by name; stop if any is missing
    missing = [l for l in links if not model.existFrame(l, pin.BODY)]
    if missing:
        raise SystemExit("%s: Pinocchio has no BODY frame for link(s) %s" % (path, ", ".join(missing)))
    fid = {l: model.getFrameId(l, pin.BODY) for l in links}

    # Links rigidly attached to the root (BODY frame on joint 0, the universe: the root link itself and its
    # fixed-joint descendants, e.g. the UR5's world, base_link and base) never move.  Pinocchio lumps their
    # inertia into model.inertias[0] and leaves it out of computeTotalMass, centerOfMass and
    # computePotentialEnergy: com is the centre of mass of the MOVING bodies only, and V has no constant
    # term from the base.  The fixtures keep Pinocchio's convention and list those links.
    root_fixed = [l for l in links if model.frames[fid[l]].parentJoint == 0]
    moving_inertial = {l: mc for l, mc in urdf_inertial.items() if l not in root_fixed}
    m_root = sum(m for l, (m, c) in urdf_inertial.items() if l in root_fixed)
    # the URDF's other inertials all made it into the model (e.g. the payload's beside <time_varying/>)
    m_urdf = sum(m for m, _ in moving_inertial.values())
    m_pin = pin.computeTotalMass(model)
    if abs(m_urdf - m_pin) > 1e-12 * max(1.0, m_urdf) or abs(model.inertias[0].mass - m_root) > 1e-12:
        raise SystemExit("%s: moving mass %.17g / base mass %.17g in Pinocchio but %.17g / %.17g in the URDF"
                         % (path, m_pin, model.inertias[0].mass, m_urdf, m_root))

    rng = np.random.default_rng(seed)
    moving_no_mass = None   # the joints whose column of M is zero, found at the first state
    names = ("placement_vs_urdf_chain", "qdd_aba_vs_Minv", "bias_vs_fd", "jacobian_qd_vs_fd", "com_jacobian_qd_vs_fd",
             "kinetic_vs_half_qdMqd", "potential_vs_sum_m_g_c", "potential_vs_urdf_links", "com_vs_urdf_links")
    E = {key: 0.0 for key in names}        # max relative error: |err|_inf / max(1, |reference|_inf)
    A = {key: 0.0 for key in names}        # max absolute error |err|_inf

    def record(key, err, ref):
        err = float(np.abs(err).max())
        A[key] = max(A[key], err)
        E[key] = max(E[key], err / max(1.0, float(np.abs(ref).max())))
    states = []
    for k in range(n):
        th = rng.uniform(-np.pi, np.pi, nv)
        qd = rng.uniform(-QD_MAX, QD_MAX, nv)
        tau = rng.uniform(-TAU_MAX, TAU_MAX, nv)
        q = angles_to_q(model, th)

        # placements and Jacobians
        fq = frame_quantities(model, data, q, fid.values())
        # placements against the URDF's joints composed by hand (the fixtures' conventions, not Pinocchio's)
        ref = urdf_chain_fk(xml_root, {model.names[i]: th[model.joints[i].idx_v] for i in range(1, model.njoints)})
        for l in links:
            p, R, _ = fq[fid[l]]
            record("placement_vs_urdf_chain", np.r_[p - ref[l][0], (R - ref[l][1]).ravel()], np.r_[p, 1.0])
        # bias J'q': classical acceleration at qdd = 0
        pin.forwardKinematics(model, data, q, qd, np.zeros(nv))
        pin.updateFramePlacements(model, data)
        bias = {f: pin.getFrameClassicalAcceleration(model, data, f, pin.LOCAL_WORLD_ALIGNED).vector.copy()
                for f in fid.values()}
        # centre of mass
        # (links without mass have no centre: null, as tvdyn eval writes it)
        massless = m_urdf == 0.0
        com = None if massless else pin.centerOfMass(model, data, q).copy()
        Jcom = None if massless else pin.jacobianCenterOfMass(model, data, q).copy()
        # energies
        T = pin.computeKineticEnergy(model, data, q, qd)
        V = pin.computePotentialEnergy(model, data, q)
        # forward dynamics and M
        M = sym(pin.crba(model, data, q).copy())
        h = pin.rnea(model, data, q, qd, np.zeros(nv)).copy()
        still = [j for j in range(nv) if not M[:, j].any()]
        moving_no_mass = still if moving_no_mass is None else moving_no_mass
        if still != moving_no_mass:
            raise SystemExit("%s: the joints whose column of M is zero are %s at state %d, %s at the first"
                             % (path, still, k, moving_no_mass))
        qdd = None
        if not still:
            qdd = pin.aba(model, data, q, qd, tau).copy()
            # ---- checks
            # qdd = M^-1 (tau - h), h = rnea(q, qd, 0) = C qd + g
            record("qdd_aba_vs_Minv", np.abs(qdd - np.linalg.solve(M, tau - h)).max(), qdd)
        elif np.linalg.matrix_rank(np.delete(np.delete(M, still, 0), still, 1)) < nv - len(still):
            raise SystemExit("%s: M is singular at state %d beyond the joints moving no mass %s" % (path, k, still))
        # ---- checks
        # T = 1/2 qd^T M qd
        record("kinetic_vs_half_qdMqd", abs(T - 0.5 * qd @ M @ qd), T)
        # V: Pinocchio's computePotentialEnergy is -sum_i m_i g^T c_i over its (lumped) bodies, with c_i the
        # world position of body i's CoM, so its zero is the root link's origin (the world frame of a
        # fixed-base model).  Checked two ways: with Pinocchio's bodies, and link by link from the URDF's own
        # <inertial> entries placed by the BODY frames (independent of Pinocchio's lumping of fixed links).
        V_bodies = -sum(model.inertias[i].mass * GRAVITY @ data.oMi[i].act(model.inertias[i].lever)
                        for i in range(1, model.njoints))
        pin.framesForwardKinematics(model, data, q)
        c_links = {l: data.oMf[fid[l]].act(c) for l, (m, c) in moving_inertial.items()}
        V_links = -sum(m * GRAVITY @ c_links[l] for l, (m, c) in moving_inertial.items())
        record("potential_vs_sum_m_g_c", abs(V - V_bodies), V)
        record("potential_vs_urdf_links", abs(V - V_links), V)
        if not massless:
            com_links = sum(m * c_links[l] for l, (m, c) in moving_inertial.items()) / m_urdf
            record("com_vs_urdf_links", np.abs(com - com_links).max(), com)

        # central differences along q(t) = q + t qd (qdd = 0), at t = +-h
        qp = pin.integrate(model, q, FD_STEP * qd)
        qm = pin.integrate(model, q, -FD_STEP * qd)
        fp = frame_quantities(model, data, qp, fid.values())
        fm = frame_quantities(model, data, qm, fid.values())
        for f, (_, R0, J0) in fq.items():
            # J'q' = d/dt (J q') at constant q'
            d_Jqd = (fp[f][2] @ qd - fm[f][2] @ qd) / (2 * FD_STEP)
            record("bias_vs_fd", np.abs(bias[f] - d_Jqd).max(), bias[f])
            # J q' = (d/dt position, omega) with omega^ = R' R^T (an extra check of the Jacobian itself)
            v_fd = (fp[f][0] - fm[f][0]) / (2 * FD_STEP)
            W = (fp[f][1] - fm[f][1]) / (2 * FD_STEP) @ R0.T
            w_fd = np.array([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]]) / 2
            Jqd = J0 @ qd
            record("jacobian_qd_vs_fd", np.abs(Jqd - np.r_[v_fd, w_fd]).max(), Jqd)
        if not massless:
            d_com = (pin.centerOfMass(model, data, qp) - pin.centerOfMass(model, data, qm)) / (2 * FD_STEP)
            record("com_jacobian_qd_vs_fd", np.abs(Jcom @ qd - d_com).max(), Jcom @ qd)

        frames = {}
        for l in links:
            p, R, J = fq[fid[l]]
            frames[l] = dict(position=p.tolist(), rotation=R.tolist(), jacobian=J.tolist(), bias=bias[fid[l]].tolist())
        states.append(dict(q=th.tolist(), qd=qd.tolist(), tau=tau.tolist(), frames=frames,
                           com=None if massless else com.tolist(),
                           com_jacobian=None if massless else Jcom.tolist(), kinetic_energy=float(T), potential_energy=float(V),
                           qdd=None if qdd is None else qdd.tolist(), M=M.tolist()))

    checks = {key: dict(max_abs=A[key], max_rel=E[key]) for key in names}
    checks.update(scale="max_abs: max over states (and links) of |error|_inf; max_rel: of "
                        "|error|_inf / max(1, |reference|_inf); the tolerances apply to max_rel",
                  fd_step=FD_STEP, fd_scheme="central, q(t) = integrate(q, t qd), t = +-fd_step",
                  tol_exact=TOL_EXACT, tol_fd=TOL_FD, time_varying_stripped=stripped)
    fd_keys = ("bias_vs_fd", "jacobian_qd_vs_fd", "com_jacobian_qd_vs_fd")
    bad = [key for key, v in E.items() if not v <= (TOL_FD if key in fd_keys else TOL_EXACT)]

    fixed = [l for l in links if child_joint_type.get(l) == "fixed"]
    doc = dict(robot=model.name, source=path, pinocchio=pin.__version__, dof=nv,
               joints=[model.names[i] for i in range(1, model.njoints)], gravity=GRAVITY.tolist(), links=links,
               root_fixed_links=root_fixed, root_fixed_mass=m_root, moving_mass=m_pin,
               seed=seed, sampling=dict(q="U(-pi,pi)", qd="U(-%g,%g)" % (QD_MAX, QD_MAX),
                                        tau="U(-%g,%g)" % (TAU_MAX, TAU_MAX)),
               states=states, checks=checks)
    if moving_no_mass:  # only then, so that the files of the other arms stay as they were
        doc["joints_moving_no_mass"] = [model.names[j + 1] for j in moving_no_mass]
    os.makedirs(outdir, exist_ok=True)
    out = os.path.join(outdir, stem + ".json")
    with open(out, "w") as fh:
        json.dump(doc, fh)
        fh.write("\n")
    print("%s -> %s: robot=%s dof=%d links=%d (on fixed joints: %s; root: %s; fixed to the root: %s) "
          "moving mass=%.6g, base mass=%.6g (not in com, V)%s"
          % (path, out, model.name, nv, len(links), ", ".join(fixed),
             ", ".join(l for l in links if l not in child_joint_type), ", ".join(root_fixed), m_pin, m_root,
             " [<time_varying> stripped]" if stripped else ""))
    for key, v in E.items():
        tol = TOL_FD if key in fd_keys else TOL_EXACT
        print("  %-24s rel %.2e  abs %.2e  (tol %.0e on rel) %s" % (key, v, A[key], tol, "ok" if v <= tol else "FAIL"))
    return not bad


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("urdfs", nargs="+")
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="tests/fixtures/reference/kinematics")
    a = ap.parse_args()
    t0 = time.time()
    ok = all([run(p, a.n, a.seed, a.out) for p in a.urdfs])
    print("pinocchio %s, %d states each, seed %d, wall %.2f s: %s"
          % (pin.__version__, a.n, a.seed, time.time() - t0, "OK" if ok else "FAILED"))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
