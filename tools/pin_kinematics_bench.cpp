// Pinocchio's side of the kinematics / forward-dynamics benchmarks (issue 13): times, for a fixed-base URDF,
//   fk_frames      forwardKinematics(q) + updateFramePlacements (all frames)
//   jacobians      computeJointJacobians(q) + updateFramePlacements + getFrameJacobian(LOCAL_WORLD_ALIGNED)
//                  for every BODY frame (= every URDF link, fixed-joint links included)
//   bias           forwardKinematics(q, qd, 0) + updateFramePlacements + getFrameClassicalAcceleration
//                  (LOCAL_WORLD_ALIGNED) for every BODY frame: J'q' of each link origin
//   com            centerOfMass(q) + jacobianCenterOfMass(q)
//   aba            aba(q, qd, tau)
//   crba_cholesky  crba(q) + nonLinearEffects(q, qd) + cholesky::decompose + cholesky::solve of
//                  M qdd = tau - h (the other exact forward dynamics, for comparison with aba)
// against the Pinocchio shipped in the `pin` wheel, built by tools/pin_kinematics_bench.sh.
//
// usage: kinematics_native ROBOT.urdf [--label NAME] [--calls N] [--batch B] [--warmup W]
//   prints one line per function, in the format of ../shared/tools/pinocchio/bench.cpp:
//   RESULT label=.. fn=.. dof=.. median_ns=.. min_ns=.. p90_ns=.. calls=..
//   (ns per call; median, min and p90 over batches of B calls; 256 fixed seeded random states cycled;
//   every output goes to memory allocated before the timed loops, and the harness counts mallocs in them:
//   exit 1 if there is any).  On stderr: the frames timed, a consistency check of aba against crba +
//   Cholesky on the first state, and the allocation count.
#include <pinocchio/parsers/urdf.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/cholesky.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace pin = pinocchio;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using CRef = Eigen::Ref<const VectorXd>;  // as bench.cpp: the argument type of the wheel's instantiations

// Allocation counter: malloc, calloc and realloc (operator new and Eigen's heap go through malloc) count
// while `counting` is set, i.e. inside the timed batches; bench() reports the count on stderr and fails
// when it is not zero.
extern "C" void * __libc_malloc(size_t);
extern "C" void * __libc_calloc(size_t, size_t);
extern "C" void * __libc_realloc(void *, size_t);
static volatile bool counting = false;
static long allocations = 0;
extern "C" void * malloc(size_t n) { if (counting) ++allocations; return __libc_malloc(n); }
extern "C" void * calloc(size_t n, size_t m) { if (counting) ++allocations; return __libc_calloc(n, m); }
extern "C" void * realloc(void * p, size_t n) { if (counting) ++allocations; return __libc_realloc(p, n); }

// google-benchmark style sinks
template<class T> inline void do_not_optimize(T const & v) { asm volatile("" : : "r,m"(v) : "memory"); }
inline void clobber() { asm volatile("" : : : "memory"); }

// one angle per dof -> Pinocchio configuration (continuous joints are (cos, sin))
static VectorXd angles_to_q(const pin::Model & model, const VectorXd & th)
{
  VectorXd q(model.nq);
  for (pin::JointIndex j = 1; j < (pin::JointIndex)model.njoints; ++j)
  {
    const auto & jm = model.joints[j];
    if (jm.nq() == jm.nv())
      q.segment(jm.idx_q(), jm.nq()) = th.segment(jm.idx_v(), jm.nv());
    else if (jm.nq() == 2 && jm.nv() == 1)
    {
      q[jm.idx_q()] = std::cos(th[jm.idx_v()]);
      q[jm.idx_q() + 1] = std::sin(th[jm.idx_v()]);
    }
    else
    {
      std::cerr << "unsupported joint " << jm.shortname() << "\n";
      std::exit(2);
    }
  }
  return q;
}

struct State
{
  VectorXd q, v, tau;
};

int main(int argc, char ** argv)
{
  if (argc < 2)
  {
    std::cerr << "usage: kinematics_native ROBOT.urdf [--label NAME] [--calls N] [--batch B] [--warmup W]\n";
    return 2;
  }
  std::string urdf = argv[1], label;
  long calls = 100000, batch = 1000, warmup = 20000;
  for (int i = 2; i < argc; ++i)
  {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) { std::cerr << "missing value for " << a << "\n"; std::exit(2); }
      return argv[++i];
    };
    if (a == "--label") label = next();
    else if (a == "--calls") calls = std::atol(next().c_str());
    else if (a == "--batch") batch = std::atol(next().c_str());
    else if (a == "--warmup") warmup = std::atol(next().c_str());
    else { std::cerr << "unknown arg " << a << "\n"; return 2; }
  }
  if (label.empty()) label = urdf;
  if (batch < 1 || calls < 1) { std::cerr << "--calls and --batch must be positive\n"; return 2; }

  pin::Model model;
  pin::urdf::buildModel(urdf, model);  // fixed base
  model.gravity.linear(Eigen::Vector3d(0, 0, -9.81));
  pin::Data data(model);
  const int nv = model.nv;

  // every BODY frame: Pinocchio keeps one per URDF link, including links on fixed joints and the root
  std::vector<pin::FrameIndex> links;
  for (pin::FrameIndex f = 0; f < (pin::FrameIndex)model.nframes; ++f)
    if (model.frames[f].type == pin::BODY) links.push_back(f);
  std::cerr << label << ": dof=" << nv << ", " << links.size() << " link frames:";
  for (auto f : links) std::cerr << " " << model.frames[f].name;
  std::cerr << "\n";

  // outputs, allocated once.  getFrameJacobian writes only the columns of the joints supporting the frame,
  // so the others stay at the zero they are initialised to.
  std::vector<MatrixXd> J(links.size(), MatrixXd::Zero(6, nv));
  pin::container::aligned_vector<pin::Motion> acc(links.size(), pin::Motion::Zero());
  const VectorXd zero = VectorXd::Zero(nv);
  VectorXd rhs(nv);

  // fixed pool of random states, cycled through in the timed loops (bench.cpp's seed and draws, with tau
  // in place of qdd)
  const int K = 256;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<State> st(K);
  for (auto & s : st)
  {
    VectorXd th(nv), v(nv), tau(nv);
    for (int i = 0; i < nv; ++i) { th[i] = M_PI * U(rng); v[i] = 2.0 * U(rng); tau[i] = 20.0 * U(rng); }
    s.q = angles_to_q(model, th); s.v = v; s.tau = tau;
  }

  // untimed: the two forward dynamics agree
  {
    const State & s = st[0];
    VectorXd qdd_aba = pin::aba(model, data, CRef(s.q), CRef(s.v), CRef(s.tau));
    pin::crba(model, data, CRef(s.q));
    pin::nonLinearEffects(model, data, CRef(s.q), CRef(s.v));
    pin::cholesky::decompose(model, data);
    rhs = s.tau - data.nle;
    pin::cholesky::solve(model, data, rhs);
    const double e = (qdd_aba - rhs).cwiseAbs().maxCoeff() / std::max(1.0, qdd_aba.cwiseAbs().maxCoeff());
    std::cerr << label << ": |aba - crba+cholesky|_inf / max(1, |qdd|_inf) = " << e << " on state 0\n";
    if (!(e < 1e-10)) { std::cerr << "CHECK FAILED\n"; return 1; }
  }

  using clk = std::chrono::steady_clock;
  std::vector<double> per(std::max(1L, calls / batch));
  bool ok = true;
  auto bench = [&](const char * name, auto && f) {
    for (long i = 0; i < warmup; ++i) f(st[i & (K - 1)]);
    const long nb = (long)per.size();
    long k = 0;
    allocations = 0;
    for (long b = 0; b < nb; ++b)
    {
      counting = true;
      auto t0 = clk::now();
      for (long i = 0; i < batch; ++i, ++k) f(st[k & (K - 1)]);
      auto t1 = clk::now();
      counting = false;
      per[b] = std::chrono::duration<double, std::nano>(t1 - t0).count() / double(batch);
    }
    if (allocations != 0)
    {
      std::fprintf(stderr, "%s fn=%s: %ld allocations in the timed loop\n", label.c_str(), name, allocations);
      ok = false;
    }
    std::sort(per.begin(), per.end());
    std::printf("RESULT label=%s fn=%s dof=%d median_ns=%.1f min_ns=%.1f p90_ns=%.1f calls=%ld\n", label.c_str(), name,
                nv, per[nb / 2], per[0], per[(nb * 9) / 10], nb * batch);
    std::fflush(stdout);
  };

  bench("fk_frames", [&](const State & s) {
    pin::forwardKinematics(model, data, CRef(s.q));
    pin::updateFramePlacements(model, data);
    do_not_optimize(data.oMf.back().translation().data()); clobber();
  });
  bench("jacobians", [&](const State & s) {
    pin::computeJointJacobians(model, data, CRef(s.q));
    pin::updateFramePlacements(model, data);
    for (size_t i = 0; i < links.size(); ++i)
      pin::getFrameJacobian(model, data, links[i], pin::LOCAL_WORLD_ALIGNED, J[i]);
    do_not_optimize(J.back().data()); clobber();
  });
  bench("bias", [&](const State & s) {
    pin::forwardKinematics(model, data, CRef(s.q), CRef(s.v), CRef(zero));
    pin::updateFramePlacements(model, data);
    for (size_t i = 0; i < links.size(); ++i)
      acc[i] = pin::getFrameClassicalAcceleration(model, data, links[i], pin::LOCAL_WORLD_ALIGNED);
    do_not_optimize(acc.back().toVector().data()); clobber();
  });
  bench("com", [&](const State & s) {
    pin::centerOfMass(model, data, CRef(s.q));
    const auto & Jc = pin::jacobianCenterOfMass(model, data, CRef(s.q));
    do_not_optimize(data.com[0].data()); do_not_optimize(Jc.data()); clobber();
  });
  bench("aba", [&](const State & s) {
    const auto & qdd = pin::aba(model, data, CRef(s.q), CRef(s.v), CRef(s.tau));
    do_not_optimize(qdd.data()); clobber();
  });
  bench("crba_cholesky", [&](const State & s) {
    pin::crba(model, data, CRef(s.q));
    pin::nonLinearEffects(model, data, CRef(s.q), CRef(s.v));
    pin::cholesky::decompose(model, data);
    rhs = s.tau - data.nle;
    pin::cholesky::solve(model, data, rhs);
    do_not_optimize(rhs.data()); clobber();
  });
  if (ok) std::fprintf(stderr, "%s: no allocations in the timed loops\n", label.c_str());
  return ok ? 0 : 1;
}
