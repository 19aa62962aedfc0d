// Spatial (6D) algebra in Featherstone's convention, used by every algorithm.
//
// Motion vectors are [angular; linear] = [omega; v], force vectors are
// [moment; force] = [n; f]. A vector "in body coordinates" is expressed in the
// body frame and, for the linear/moment part, taken about the body-frame origin.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace chitin {

template <typename Scalar> using Vec3Tpl = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar> using Vec4Tpl = Eigen::Matrix<Scalar, 4, 1>;
template <typename Scalar> using Vec6Tpl = Eigen::Matrix<Scalar, 6, 1>;
template <typename Scalar> using Mat3Tpl = Eigen::Matrix<Scalar, 3, 3>;
template <typename Scalar> using Mat6Tpl = Eigen::Matrix<Scalar, 6, 6>;
template <typename Scalar> using VecXTpl = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <typename Scalar> using MatXTpl = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <typename Scalar> using Mat3XTpl = Eigen::Matrix<Scalar, 3, Eigen::Dynamic>;

using Vec3 = Vec3Tpl<double>;
using Vec6 = Vec6Tpl<double>;
using Mat3 = Mat3Tpl<double>;
using Mat6 = Mat6Tpl<double>;
using VecX = VecXTpl<double>;
using MatX = MatXTpl<double>;

/// Skew-symmetric matrix: skew(a) * b == a.cross(b).
template <typename Scalar>
inline Mat3Tpl<Scalar> skew(const Vec3Tpl<Scalar>& a) {
  Mat3Tpl<Scalar> s;
  s << Scalar(0), -a.z(), a.y(), a.z(), Scalar(0), -a.x(), -a.y(), a.x(), Scalar(0);
  return s;
}

/// Rigid transform: the pose of a child frame C in a parent frame P.
/// A point with child coordinates x has parent coordinates rotation * x + translation.
template <typename Scalar>
struct TransformTpl {
  using Vec3 = Vec3Tpl<Scalar>;
  using Vec6 = Vec6Tpl<Scalar>;
  using Mat3 = Mat3Tpl<Scalar>;
  using Mat6 = Mat6Tpl<Scalar>;

  Mat3 rotation = Mat3::Identity();     // columns: child axes in parent coordinates
  Vec3 translation = Vec3::Zero();      // child origin in parent coordinates

  TransformTpl() = default;
  TransformTpl(const Mat3& r, const Vec3& p) : rotation(r), translation(p) {}

  static TransformTpl Identity() { return TransformTpl(); }
  static TransformTpl RotX(Scalar angle) {
    return TransformTpl(Eigen::AngleAxis<Scalar>(angle, Vec3::UnitX()).toRotationMatrix(), Vec3::Zero());
  }
  static TransformTpl RotZ(Scalar angle) {
    return TransformTpl(Eigen::AngleAxis<Scalar>(angle, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero());
  }
  static TransformTpl Translation(const Vec3& p) { return TransformTpl(Mat3::Identity(), p); }

  /// Composition: (parent<-mid) * (mid<-child) = parent<-child.
  TransformTpl operator*(const TransformTpl& child) const {
    return TransformTpl(rotation * child.rotation, translation + rotation * child.translation);
  }
  TransformTpl inverse() const {
    const Mat3 rt = rotation.transpose();
    return TransformTpl(rt, -(rt * translation));
  }

  /// Point from child to parent coordinates.
  Vec3 actPoint(const Vec3& x) const { return rotation * x + translation; }

  /// Motion vector from child to parent coordinates.
  Vec6 actMotion(const Vec6& m) const {
    Vec6 out;
    out.template head<3>() = rotation * m.template head<3>();
    out.template tail<3>() = rotation * m.template tail<3>() + translation.cross(out.template head<3>());
    return out;
  }
  /// Motion vector from parent to child coordinates.
  Vec6 invActMotion(const Vec6& m) const {
    Vec6 out;
    out.template head<3>() = rotation.transpose() * m.template head<3>();
    out.template tail<3>() =
        rotation.transpose() * (m.template tail<3>() - translation.cross(m.template head<3>()));
    return out;
  }
  /// Force vector from child to parent coordinates.
  Vec6 actForce(const Vec6& f) const {
    Vec6 out;
    out.template tail<3>() = rotation * f.template tail<3>();
    out.template head<3>() = rotation * f.template head<3>() + translation.cross(out.template tail<3>());
    return out;
  }
  /// Force vector from parent to child coordinates.
  Vec6 invActForce(const Vec6& f) const {
    Vec6 out;
    out.template tail<3>() = rotation.transpose() * f.template tail<3>();
    out.template head<3>() =
        rotation.transpose() * (f.template head<3>() - translation.cross(f.template tail<3>()));
    return out;
  }

  /// 6x6 matrix X taking motion vectors from parent to child coordinates
  /// (so X^T takes force vectors from child to parent coordinates).
  Mat6 parentToChildMotionMatrix() const {
    Mat6 x;
    const Mat3 e = rotation.transpose();
    x.template topLeftCorner<3, 3>() = e;
    x.template topRightCorner<3, 3>().setZero();
    x.template bottomLeftCorner<3, 3>() = -e * skew<Scalar>(translation);
    x.template bottomRightCorner<3, 3>() = e;
    return x;
  }

  /// Body-coordinates spatial inertia of the child, expressed in parent
  /// coordinates: X^T I X. Exploits the block structure of X and the symmetry
  /// of I (I must be symmetric), which matters in the articulated-body pass.
  Mat6 inertiaToParent(const Mat6& inertia) const {
    Mat6 out;
    inertiaToParentImpl<false>(inertia, out);
    return out;
  }
  /// out += X^T I X (I symmetric), without a 6x6 temporary.
  void addInertiaToParent(const Mat6& inertia, Mat6& out) const { inertiaToParentImpl<true>(inertia, out); }

 private:
  // R S R^T for a symmetric 3x3 block S (upper triangle computed, then mirrored).
  static void rotateSymmetric(const Mat3& r, const Mat3& s, Mat3& out) {
    Mat3 t;
    t.noalias() = r * s;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) out(i, j) = t(i, 0) * r(j, 0) + t(i, 1) * r(j, 1) + t(i, 2) * r(j, 2);
    out(1, 0) = out(0, 1);
    out(2, 0) = out(0, 2);
    out(2, 1) = out(1, 2);
  }

  template <bool kAdd>
  void inertiaToParentImpl(const Mat6& inertia, Mat6& out) const {
    // Rotate first: I_r = blockdiag(R) I blockdiag(R)^T = [a b; b^T d].
    const Mat3& r = rotation;
    Mat3 a, d, t, b;
    rotateSymmetric(r, inertia.template topLeftCorner<3, 3>(), a);
    rotateSymmetric(r, inertia.template bottomRightCorner<3, 3>(), d);
    t.noalias() = r * inertia.template topRightCorner<3, 3>();
    b.noalias() = t * r.transpose();
    // Then shift the origin: X^T I_r X with X = [1 0; -P 1], X^T = [1 P; 0 1], P = skew(p):
    //   top right  tr = b + P d,   bottom right d,
    //   top left   a + P b^T - b P - P d P = a + P b^T - tr P (symmetric).
    const Scalar px = translation.x(), py = translation.y(), pz = translation.z();
    Mat3 tr;
    for (int j = 0; j < 3; ++j) {
      tr(0, j) = b(0, j) - pz * d(1, j) + py * d(2, j);
      tr(1, j) = b(1, j) + pz * d(0, j) - px * d(2, j);
      tr(2, j) = b(2, j) - py * d(0, j) + px * d(1, j);
    }
    // (P b^T)(i, j) = P.row(i) . b.row(j);  (tr P)(i, j) = tr.row(i) . P.col(j).
    auto pbt = [&](int i, int j) -> Scalar {
      switch (i) {
        case 0: return py * b(j, 2) - pz * b(j, 1);
        case 1: return pz * b(j, 0) - px * b(j, 2);
        default: return px * b(j, 1) - py * b(j, 0);
      }
    };
    auto trp = [&](int i, int j) -> Scalar {
      switch (j) {
        case 0: return pz * tr(i, 1) - py * tr(i, 2);
        case 1: return px * tr(i, 2) - pz * tr(i, 0);
        default: return py * tr(i, 0) - px * tr(i, 1);
      }
    };
    Scalar tl[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) tl[i][j] = a(i, j) + pbt(i, j) - trp(i, j);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < i; ++j) tl[i][j] = tl[j][i];
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        if (kAdd) {
          out(i, j) += tl[i][j];
          out(i, j + 3) += tr(i, j);
          out(i + 3, j) += tr(j, i);
          out(i + 3, j + 3) += d(i, j);
        } else {
          out(i, j) = tl[i][j];
          out(i, j + 3) = tr(i, j);
          out(i + 3, j) = tr(j, i);
          out(i + 3, j + 3) = d(i, j);
        }
      }
  }

 public:
  template <typename Other>
  TransformTpl<Other> cast() const {
    return TransformTpl<Other>(rotation.template cast<Other>(), translation.template cast<Other>());
  }
};

using Transform = TransformTpl<double>;

/// Motion cross product v x m.
template <typename Scalar>
inline Vec6Tpl<Scalar> crossMotion(const Vec6Tpl<Scalar>& v, const Vec6Tpl<Scalar>& m) {
  Vec6Tpl<Scalar> out;
  const auto w = v.template head<3>();
  out.template head<3>() = w.cross(m.template head<3>());
  out.template tail<3>() = w.cross(m.template tail<3>()) + v.template tail<3>().cross(m.template head<3>());
  return out;
}

/// Force cross product v x* f.
template <typename Scalar>
inline Vec6Tpl<Scalar> crossForce(const Vec6Tpl<Scalar>& v, const Vec6Tpl<Scalar>& f) {
  Vec6Tpl<Scalar> out;
  const auto w = v.template head<3>();
  out.template head<3>() = w.cross(f.template head<3>()) + v.template tail<3>().cross(f.template tail<3>());
  out.template tail<3>() = w.cross(f.template tail<3>());
  return out;
}

/// Spatial inertia about the body origin from mass, centre of mass c and the
/// rotational inertia about the centre of mass (all in body coordinates).
template <typename Scalar>
inline Mat6Tpl<Scalar> spatialInertia(Scalar mass, const Vec3Tpl<Scalar>& com, const Mat3Tpl<Scalar>& inertia_com) {
  Mat6Tpl<Scalar> out;
  const Mat3Tpl<Scalar> cx = skew<Scalar>(com);
  out.template topLeftCorner<3, 3>() = inertia_com - mass * cx * cx;
  out.template topRightCorner<3, 3>() = mass * cx;
  out.template bottomLeftCorner<3, 3>() = -mass * cx;
  out.template bottomRightCorner<3, 3>() = mass * Mat3Tpl<Scalar>::Identity();
  return out;
}

/// Rotation matrix of a quaternion stored as (w, x, y, z); normalises first so
/// that integrator stages slightly off the unit sphere still give a rotation.
template <typename Scalar, typename Derived>
inline Mat3Tpl<Scalar> quaternionToRotation(const Eigen::MatrixBase<Derived>& wxyz) {
  Eigen::Quaternion<Scalar> quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  quat.normalize();
  return quat.toRotationMatrix();
}

}  // namespace chitin
