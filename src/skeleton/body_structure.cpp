// The structure-based body finder: roles from the tree and the geometry, no names.
//
// Steps (docs/conventions.md, "Structure"):
// 1. Limb pairs: two sibling subtrees with the same shape (node counts within a quarter) and the
//    same reach (longest chain of bone lengths, within 15 %) whose chain ends are apart in the
//    poses. The largest two pairs that do not nest are the legs and the arms.
// 2. Which pair is the legs: the spine runs from one pair's parent to the other's; the legs go
//    down from it (Ŝ: pelvis -> chest), the arms do not. Decided on the rest pose when it is a
//    standing body, else on the motion's poses.
// 3. Chain positions: knee = the joint between the two longest bones of the leg chain (hip and
//    ankle on either side, then toe and toe end); wrist = the first joint of the arm chain where
//    the fingers branch (else its last joint), elbow and shoulder the two joints above. Helper
//    bones (twist, share, roll) never count as joints: their bones add to the next one.
// 4. Head: the chest's other child that reaches highest; neck = its first joint, head = the first
//    joint below which the chain branches (eyes, jaw) or its last joint. A head chain of one joint
//    (no neck joint) gets the chest point as its neck: the neck's base.
// 5. Left and right from the body: left = up x forward, forward from the feet.
#include "body_structure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>

#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut::detail {

namespace {

std::string lower_ascii(std::string_view s) {
  std::string out(s);
  for (auto& ch : out) {
    if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
  }
  return out;
}

struct tree {
  const skeleton& s;
  std::vector<std::vector<int>> children;
  std::vector<double> len;    // bone length into the point: |OFFSET|
  std::vector<double> reach;  // longest chain of bone lengths below the point
  std::vector<int> size;      // points in the subtree, itself included
  std::vector<std::uint8_t> helper;

  explicit tree(const skeleton& sk) : s(sk) {
    const std::size_t n = s.num_points();
    children.resize(n);
    len.resize(n);
    reach.assign(n, 0.0);
    size.assign(n, 1);
    helper.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& o = s.offsets[i];
      len[i] = s.parents[i] < 0 ? 0.0 : std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
      if (s.parents[i] >= 0) children[static_cast<std::size_t>(s.parents[i])].push_back(static_cast<int>(i));
      helper[i] = is_helper_bone(s.names[i]) ? 1 : 0;
    }
    for (std::size_t k = n; k-- > 0;) {
      const int p = s.parents[k];
      if (p < 0) continue;
      const auto pi = static_cast<std::size_t>(p);
      reach[pi] = std::max(reach[pi], len[k] + reach[k]);
      size[pi] += size[k];
    }
  }
  double span(int i) const { return len[static_cast<std::size_t>(i)] + reach[static_cast<std::size_t>(i)]; }
  bool is_ancestor(int a, int b) const {  // a is b or above it
    for (int x = b; x >= 0; x = s.parents[static_cast<std::size_t>(x)]) {
      if (x == a) return true;
    }
    return false;
  }
  // The chain from `from` down to a leaf, taking the child with the longest span each step.
  std::vector<int> main_path(int from) const {
    std::vector<int> path{from};
    for (int x = from;;) {
      const auto& c = children[static_cast<std::size_t>(x)];
      if (c.empty()) break;
      int best = c[0];
      for (int k : c) {
        if (span(k) > span(best) + 1e-12) best = k;
      }
      path.push_back(best);
      x = best;
    }
    return path;
  }
  // Children that are real parts: not helper bones, with some length below or at them.
  int substantive_children(int x) const {
    int n = 0;
    for (int k : children[static_cast<std::size_t>(x)]) {
      if (!helper[static_cast<std::size_t>(k)] && span(k) > 0.0) ++n;
    }
    return n;
  }
};

// A chain's joints that count (helper bones dropped), with the bone length into each from the
// previous one kept (path length: an inline helper adds its length to the next joint's bone).
struct chain {
  std::vector<int> nodes;
  std::vector<double> bone;  // bone[0] = length from the chain's parent
};
chain significant(const tree& t, const std::vector<int>& path) {
  chain c;
  double acc = 0.0;
  for (int x : path) {
    acc += t.len[static_cast<std::size_t>(x)];
    if (t.helper[static_cast<std::size_t>(x)]) continue;
    c.nodes.push_back(x);
    c.bone.push_back(acc);
    acc = 0.0;
  }
  return c;
}

struct limb_pair {
  int parent, a, b;
  double score;
};

Eigen::Vector3d unit_or_zero(const Eigen::Vector3d& v) {
  const double n = v.norm();
  return n > 1e-12 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// Mean over the poses of how much the chains' ends go down from `from` along -Ŝ (Ŝ: from -> to),
// as a cosine in [-1, 1].
double downness(const pose_set& poses, int from, int to, std::span<const int> ends) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& p : poses) {
    const Eigen::Vector3d up =
        unit_or_zero(p[static_cast<std::size_t>(to)] - p[static_cast<std::size_t>(from)]);
    if (up.squaredNorm() == 0.0) continue;
    for (int e : ends) {
      const Eigen::Vector3d d =
          unit_or_zero(p[static_cast<std::size_t>(e)] - p[static_cast<std::size_t>(from)]);
      sum += -d.dot(up);
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace

bool is_helper_bone(std::string_view name) {
  const std::string l = lower_ascii(name);
  for (const char* w : {"twist", "share", "roll", "helper", "\xe6\x8d\xa9" /* 捩 */}) {
    if (l.find(w) != std::string::npos) return true;
  }
  return l.rfind("mch-", 0) == 0;
}

pose_set rest_poses(const skeleton& s) {
  std::vector<Eigen::Vector3d> pos(s.num_points());
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    const Eigen::Vector3d off(s.offsets[i][0], s.offsets[i][1], s.offsets[i][2]);
    pos[i] = s.parents[i] < 0 ? off : pos[static_cast<std::size_t>(s.parents[i])] + off;
  }
  return {pos};
}

pose_set sampled_poses(const motion& m, std::size_t max_frames) {
  pose_set out;
  const std::size_t n = m.num_frames;
  if (n == 0 || m.skeleton.num_points() == 0) return out;
  const std::size_t k = std::min(max_frames, n);
  const fk_plan plan(m.skeleton);
  std::vector<Eigen::Vector3d> pos(m.skeleton.num_points());
  std::vector<Eigen::Quaterniond> rot(m.skeleton.num_points());
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t f = k > 1 ? i * (n - 1) / (k - 1) : 0;
    plan.run(m.frame(f), pos, rot);
    out.push_back(pos);
  }
  return out;
}

double left_side_score(const skeleton& s, const pose_set& poses, int pelvis, int chest, int hip_a, int hip_b,
                       int ankle_a, int ankle_b, int toe_a, int toe_b) {
  if (pelvis < 0 || chest < 0 || hip_a < 0 || hip_b < 0 || ankle_a < 0 || ankle_b < 0 || poses.empty())
    return 0.0;
  const tree t(s);
  // The foot's far point: the toe (or the ankle's longest child) or the toe's End Site, whichever
  // is further from the ankle in the first pose.
  auto far_point = [&](int ankle, int toe) {
    std::vector<int> cands;
    if (toe >= 0) cands.push_back(toe);
    for (int c : t.children[static_cast<std::size_t>(ankle)]) cands.push_back(c);
    if (toe >= 0) {
      for (int c : t.children[static_cast<std::size_t>(toe)]) cands.push_back(c);
    }
    int best = -1;
    double best_d = 0.0;
    for (int c : cands) {
      const double d =
          (poses[0][static_cast<std::size_t>(c)] - poses[0][static_cast<std::size_t>(ankle)]).norm();
      if (d > best_d) {
        best_d = d;
        best = c;
      }
    }
    return best;
  };
  const int fa = far_point(ankle_a, toe_a), fb = far_point(ankle_b, toe_b);
  if (fa < 0 || fb < 0) return 0.0;
  double sum = 0.0;
  for (const auto& p : poses) {
    auto P = [&](int i) { return p[static_cast<std::size_t>(i)]; };
    const Eigen::Vector3d up = unit_or_zero(P(chest) - P(pelvis));
    auto across = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(up) * up); };
    const Eigen::Vector3d forward = unit_or_zero(across(P(fa) - P(ankle_a)) + across(P(fb) - P(ankle_b)));
    const Eigen::Vector3d lateral = unit_or_zero(across(P(hip_a) - P(hip_b)));
    sum += lateral.dot(up.cross(forward));
  }
  return sum / static_cast<double>(poses.size());
}

namespace {

// Step 1: pairs of sibling subtrees of the same shape and reach whose ends are apart in the
// poses, best (longest reach) first.
std::vector<limb_pair> find_limb_pairs(const tree& t, const skeleton& s, const pose_set& poses) {
  std::vector<limb_pair> pairs;
  for (std::size_t p = 0; p < s.num_points(); ++p) {
    const auto& c = t.children[p];
    if (c.size() > 64) continue;  // no body joint has that many children (bounded work on odd files)
    for (std::size_t i = 0; i < c.size(); ++i) {
      for (std::size_t j = i + 1; j < c.size(); ++j) {
        const int a = c[i], b = c[j];
        if (t.helper[static_cast<std::size_t>(a)] || t.helper[static_cast<std::size_t>(b)]) continue;
        if (s.end_site[static_cast<std::size_t>(a)] || s.end_site[static_cast<std::size_t>(b)]) continue;
        const double ra = t.span(a), rb = t.span(b);
        if (!(std::min(ra, rb) > 0.0) || std::abs(ra - rb) > 0.15 * std::max(ra, rb)) continue;
        const int sa = t.size[static_cast<std::size_t>(a)], sb = t.size[static_cast<std::size_t>(b)];
        if (std::abs(sa - sb) > std::max(1, std::max(sa, sb) / 4)) continue;
        const int ea = t.main_path(a).back(), eb = t.main_path(b).back();
        double apart = 0.0;
        for (const auto& pose : poses)
          apart += (pose[static_cast<std::size_t>(ea)] - pose[static_cast<std::size_t>(eb)]).norm();
        apart /= static_cast<double>(poses.size());
        if (apart < 0.05 * 0.5 * (ra + rb)) continue;  // the same chain twice (MMD's D bones)
        pairs.push_back({static_cast<int>(p), a, b, 0.5 * (ra + rb)});
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const limb_pair& x, const limb_pair& y) { return x.score > y.score; });
  return pairs;
}

// The best pair that does not nest in the first one and reaches at least 30 % as far.
const limb_pair* second_pair(const tree& t, const std::vector<limb_pair>& pairs) {
  const limb_pair& p1 = pairs[0];
  for (std::size_t k = 1; k < pairs.size(); ++k) {
    const limb_pair& q = pairs[k];
    auto inside = [&](int x, const limb_pair& in) {
      return t.is_ancestor(in.a, x) || t.is_ancestor(in.b, x);
    };
    if (inside(q.parent, p1) || inside(p1.parent, q)) continue;
    if (q.score < 0.3 * p1.score) return nullptr;
    return &q;
  }
  return nullptr;
}

// The top of the spine when `legs` are the legs: the arms' parent, or, both pairs at one joint,
// the end of that joint's other longest child.
int spine_top(const tree& t, const limb_pair& legs, const limb_pair& arms) {
  if (legs.parent != arms.parent) return arms.parent;
  int best = -1;
  for (int c : t.children[static_cast<std::size_t>(legs.parent)]) {
    if (c == legs.a || c == legs.b || c == arms.a || c == arms.b) continue;
    if (best < 0 || t.span(c) > t.span(best)) best = c;
  }
  return best >= 0 ? t.main_path(best).back() : -1;
}

// Step 2: how much `legs` go down from the spine (a cosine; -1 when there is no spine).
double leg_down(const tree& t, const pose_set& poses, const limb_pair& legs, const limb_pair& arms) {
  const int top = spine_top(t, legs, arms);
  if (top < 0) return -1.0;
  const int ends[] = {t.main_path(legs.a).back(), t.main_path(legs.b).back()};
  return downness(poses, legs.parent, top, ends);
}

struct leg_roles {
  int hip = -1, knee = -1, ankle = -1, toe = -1, toe_end = -1;
  double conf = 0.0;
};

// Step 3, legs: the knee between the two longest bones of the chain.
leg_roles find_leg(const tree& t, const skeleton& s, int from) {
  leg_roles r;
  const chain c = significant(t, t.main_path(from));
  const std::size_t n = c.nodes.size();
  double best = -1.0;
  std::size_t k_best = 0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (s.end_site[static_cast<std::size_t>(c.nodes[k])]) continue;
    const double m = std::min(c.bone[k], c.bone[k + 1]);
    if (m > best) {
      best = m;
      k_best = k;
    }
  }
  if (best <= 0.0) return r;
  r.hip = c.nodes[k_best - 1];
  r.knee = c.nodes[k_best];
  r.ankle = c.nodes[k_best + 1];
  if (k_best + 2 < n) r.toe = c.nodes[k_best + 2];
  if (k_best + 3 < n) r.toe_end = c.nodes[k_best + 3];
  const double ratio =
      std::min(c.bone[k_best], c.bone[k_best + 1]) / std::max(c.bone[k_best], c.bone[k_best + 1]);
  r.conf = clamp01((ratio - 0.4) / 0.3);
  return r;
}

struct arm_roles {
  int shoulder = -1, elbow = -1, wrist = -1;
  double conf = 0.0;
};

// Step 3, arms: the wrist where the fingers branch (else the last joint that is not a short hand
// or finger bone), the elbow and shoulder the two joints above.
arm_roles find_arm(const tree& t, const skeleton& s, int from) {
  arm_roles r;
  const chain c = significant(t, t.main_path(from));
  std::vector<int> joints;
  for (int x : c.nodes) {
    if (!s.end_site[static_cast<std::size_t>(x)]) joints.push_back(x);
  }
  if (joints.size() < 3) return r;
  std::size_t w = joints.size() - 1;
  bool branch = false;
  for (std::size_t k = 2; k < joints.size(); ++k) {
    if (t.substantive_children(joints[k]) >= 2) {
      w = k;
      branch = true;
      break;
    }
  }
  if (!branch) {
    // No fingers branch: a short last bone is the hand or a finger, not the forearm.
    double longest = 0.0;
    std::vector<double> into(joints.size(), 0.0);
    for (std::size_t k = 0, j = 0; k < c.nodes.size(); ++k) {
      if (s.end_site[static_cast<std::size_t>(c.nodes[k])]) continue;
      into[j++] = c.bone[k];
    }
    for (double b : into) longest = std::max(longest, b);
    while (w > 2 && into[w] < 0.35 * longest) --w;
  }
  r.wrist = joints[w];
  r.elbow = joints[w - 1];
  r.shoulder = joints[w - 2];
  const bool ends_in_site = !t.children[static_cast<std::size_t>(joints.back())].empty();
  r.conf = branch || ends_in_site ? 1.0 : 0.7;
  return r;
}

void put(structure_roles& out, role r, int p, double c) {
  if (p < 0) return;
  out.point[static_cast<std::size_t>(r)] = p;
  out.confidence[static_cast<std::size_t>(r)] = c;
}

// Step 5: left and right from the body (the feet and hips, then each arm with the leg of its
// side); returns the certainty of the legs' side as a signed score.
double assign_sides(structure_roles& out, const skeleton& s, const pose_set& poses, int pelvis, int up_point,
                    const leg_roles& la, const leg_roles& lb, const arm_roles& aa, const arm_roles& ab,
                    double assign_conf) {
  const double leg_side =
      left_side_score(s, poses, pelvis, up_point, la.hip, lb.hip, la.ankle, lb.ankle, la.toe, lb.toe);
  const bool a_left = leg_side >= 0.0;
  // Arms: on the same side as the leg of that side.
  double arm_side = 0.0;
  for (const auto& p : poses) {
    auto P = [&](int i) { return p[static_cast<std::size_t>(i)]; };
    const Eigen::Vector3d lat = unit_or_zero(P(la.hip) - P(lb.hip));
    arm_side += unit_or_zero(P(aa.shoulder) - P(ab.shoulder)).dot(lat);
  }
  arm_side /= static_cast<double>(poses.size());
  const bool arm_a_with_leg_a = arm_side >= 0.0;
  const double side_conf = clamp01(std::abs(leg_side) / 0.5);
  const leg_roles& left_leg = a_left ? la : lb;
  const leg_roles& right_leg = a_left ? lb : la;
  const bool arm_a_left = arm_a_with_leg_a == a_left;
  const arm_roles& left_arm = arm_a_left ? aa : ab;
  const arm_roles& right_arm = arm_a_left ? ab : aa;
  const double arm_side_conf = std::min(side_conf, clamp01(std::abs(arm_side) / 0.5));
  for (auto [lg, side] : {std::pair{&left_leg, 0}, std::pair{&right_leg, 1}}) {
    const double c = std::min({assign_conf, side_conf, lg->conf});
    put(out, side == 0 ? role::left_hip : role::right_hip, lg->hip, c);
    put(out, side == 0 ? role::left_knee : role::right_knee, lg->knee, c);
    put(out, side == 0 ? role::left_ankle : role::right_ankle, lg->ankle, c);
    put(out, side == 0 ? role::left_toe : role::right_toe, lg->toe, c);
    put(out, side == 0 ? role::left_toe_end : role::right_toe_end, lg->toe_end, c);
  }
  for (auto [am, side] : {std::pair{&left_arm, 0}, std::pair{&right_arm, 1}}) {
    const double c = std::min({assign_conf, arm_side_conf, am->conf});
    put(out, side == 0 ? role::left_shoulder : role::right_shoulder, am->shoulder, c);
    put(out, side == 0 ? role::left_elbow : role::right_elbow, am->elbow, c);
    put(out, side == 0 ? role::left_wrist : role::right_wrist, am->wrist, c);
  }
  return leg_side;
}

// Step 4: the head chain is the chest's other child reaching highest above it; neck = its first
// joint, head = the first joint below which it branches (or its last). Returns how far the head
// top is above the chest (a cosine; 0 without a head chain).
double assign_head(structure_roles& out, const tree& t, const skeleton& s, const pose_set& poses, int chest,
                   int pelvis, const limb_pair& legs, const limb_pair& arms, double assign_conf,
                   bool& found) {
  int head_chain = -1;
  double best_up = 0.0;
  for (int c : t.children[static_cast<std::size_t>(chest)]) {
    if (c == arms.a || c == arms.b || c == legs.a || c == legs.b || s.end_site[static_cast<std::size_t>(c)])
      continue;
    double up_sum = 0.0;
    for (const auto& p : poses) {
      const Eigen::Vector3d up =
          unit_or_zero(p[static_cast<std::size_t>(chest)] - p[static_cast<std::size_t>(pelvis)]);
      double hi = 0.0;
      // Depth-first order: the subtree of c is the range [c, c + size).
      const auto c0 = static_cast<std::size_t>(c);
      for (std::size_t x = c0; x < c0 + static_cast<std::size_t>(t.size[c0]); ++x) {
        hi = std::max(hi, (p[x] - p[static_cast<std::size_t>(chest)]).dot(up));
      }
      up_sum += hi;
    }
    if (up_sum > best_up) {
      best_up = up_sum;
      head_chain = c;
    }
  }
  found = head_chain >= 0;
  if (!found) return 0.0;
  int x = head_chain;
  for (;;) {
    if (!t.helper[static_cast<std::size_t>(x)] && t.substantive_children(x) >= 2) break;
    int next = -1;
    for (int k : t.children[static_cast<std::size_t>(x)]) {
      if (s.end_site[static_cast<std::size_t>(k)]) continue;
      if (next < 0 || t.span(k) > t.span(next)) next = k;
    }
    if (next < 0) break;
    x = next;
  }
  const int head_end = t.main_path(x).back();
  const double head_up =
      downness(poses, chest, pelvis, std::span<const int>(&head_end, 1));  // the head top above the chest
  const double c = std::min(assign_conf, clamp01(head_up / 0.5));
  // A head joint straight on the chest (no neck joint of its own, as in skeletons whose head
  // bone leaves the collar): the neck's base is the chest point the head chain leaves from.
  put(out, role::neck, x != head_chain ? head_chain : chest, c);
  put(out, role::head, x, c);
  return head_up;
}

}  // namespace

structure_roles find_roles_by_structure(const skeleton& s, const pose_set& poses) {
  structure_roles out;
  out.point.fill(-1);
  out.confidence.fill(0.0);
  if (s.num_points() < 5 || poses.empty()) {
    out.note = "too few points for a body";
    return out;
  }
  const tree t(s);
  const std::vector<limb_pair> pairs = find_limb_pairs(t, s, poses);
  if (pairs.empty()) {
    out.note = "no two mirror-image chains (legs or arms) leave any joint";
    return out;
  }
  const limb_pair p1 = pairs[0];
  const limb_pair* p2 = second_pair(t, pairs);
  if (!p2) {
    out.note = "one pair of limbs only (no second pair of mirror-image chains for the arms or legs)";
    return out;
  }
  const double d1 = leg_down(t, poses, p1, *p2), d2 = leg_down(t, poses, *p2, p1);
  const bool first_legs = d1 >= d2;
  const limb_pair legs = first_legs ? p1 : *p2;
  const limb_pair arms = first_legs ? *p2 : p1;
  const double down = std::max(d1, d2);
  const double assign_conf = clamp01(std::abs(d1 - d2) / 0.6) * clamp01((down - 0.2) / 0.5);
  char buf[400];
  if (down < 0.2) {
    std::snprintf(buf, sizeof buf, "no pair of limbs goes down from the body (best %.2f as a cosine)", down);
    out.note = buf;
    return out;
  }
  const int pelvis = legs.parent;
  const int chest = arms.parent;
  put(out, role::hips, pelvis, assign_conf);
  if (chest != pelvis) put(out, role::chest, chest, assign_conf);
  const leg_roles la = find_leg(t, s, legs.a), lb = find_leg(t, s, legs.b);
  const arm_roles aa = find_arm(t, s, arms.a), ab = find_arm(t, s, arms.b);
  if (la.knee < 0 || lb.knee < 0 || aa.wrist < 0 || ab.wrist < 0) {
    out.note =
        "the leg or arm chains are too short (a leg needs hip, knee and ankle; an arm shoulder, elbow and "
        "wrist)";
    return out;
  }
  const int up_point = chest != pelvis ? chest : spine_top(t, legs, arms);
  const double leg_side = assign_sides(out, s, poses, pelvis, up_point, la, lb, aa, ab, assign_conf);
  bool has_head = false;
  const double head_up = assign_head(out, t, s, poses, chest, pelvis, legs, arms, assign_conf, has_head);
  out.humanoid = true;
  out.standing = down > 0.6 && (!has_head || head_up > 0.5);
  std::snprintf(buf, sizeof buf,
                "legs from %s, arms from %s (legs point down %.2f, the other pair %.2f as cosines); "
                "left/right from the "
                "feet and hips, certainty %.2f",
                s.names[static_cast<std::size_t>(pelvis)].c_str(),
                s.names[static_cast<std::size_t>(chest)].c_str(), down, std::min(d1, d2), std::abs(leg_side));
  out.note = buf;
  return out;
}

}  // namespace dancecut::detail
