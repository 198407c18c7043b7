#pragma once
/// \file RigidTransform.h
/// Products of rigid transforms written out for forward kinematics and the
/// collision checker's inner loop. Eigen's Isometry3d product goes through
/// its generic product of 4x4 blocks, which GCC does not inline at -O2: it
/// and AngleAxis's rotation matrix were half of every arm check's time
/// (`perf record` of `explore scenes/drone_manipulators.yaml --auto
/// --minima 1`). These give the same transforms up to rounding.

#include <Eigen/Geometry>
#include <cmath>

namespace mex {

/// \p out = \p a * \p b for rigid transforms; \p out may alias either.
inline void composeRigid(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                         Eigen::Isometry3d& out) {
    const double* A = a.data();  // column major 4x4
    const double* B = b.data();
    double o[12];
    for (int c = 0; c < 4; ++c) {
        const double b0 = B[4 * c], b1 = B[4 * c + 1], b2 = B[4 * c + 2];
        for (int r = 0; r < 3; ++r)
            o[3 * c + r] = A[r] * b0 + A[4 + r] * b1 + A[8 + r] * b2 + (c == 3 ? A[12 + r] : 0.0);
    }
    double* O = out.data();
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 3; ++r)
            O[4 * c + r] = o[3 * c + r];
        O[4 * c + 3] = c == 3 ? 1.0 : 0.0;
    }
}

/// The translation of \p a * \p b, as composeRigid() computes it, into
/// \p out, whose rotation is left as it is; \p out must not alias \p a.
/// With composeRotation(), the two halves of composeRigid(): a shape's
/// position decides most collision tests before its rotation is needed.
inline void composeTranslation(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                               Eigen::Isometry3d& out) {
    const double* A = a.data();
    const double* B = b.data();
    double* O = out.data();
    const double b0 = B[12], b1 = B[13], b2 = B[14];
    for (int r = 0; r < 3; ++r)
        O[12 + r] = A[r] * b0 + A[4 + r] * b1 + A[8 + r] * b2 + A[12 + r];
    O[15] = 1.0;
}

/// The rotation of \p a * \p b, as composeRigid() computes it, into \p out,
/// whose translation is left as it is; \p out must not alias \p a or \p b.
inline void composeRotation(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                            Eigen::Isometry3d& out) {
    const double* A = a.data();
    const double* B = b.data();
    double* O = out.data();
    for (int c = 0; c < 3; ++c) {
        const double b0 = B[4 * c], b1 = B[4 * c + 1], b2 = B[4 * c + 2];
        for (int r = 0; r < 3; ++r)
            O[4 * c + r] = A[r] * b0 + A[4 + r] * b1 + A[8 + r] * b2 + 0.0;
        O[4 * c + 3] = 0.0;
    }
}

/// \p t = \p t * translation(\p v): a move along \p t's own axes.
inline void translateLocal(Eigen::Isometry3d& t, const Eigen::Vector3d& v) {
    double* T = t.data();
    for (int r = 0; r < 3; ++r)
        T[12 + r] += T[r] * v.x() + T[4 + r] * v.y() + T[8 + r] * v.z();
}

/// \p t = \p t * rotation(\p angle about unit \p axis of \p t's frame).
/// Coordinate axes, the common joint axes, mix two columns only.
inline void rotateLocal(Eigen::Isometry3d& t, const Eigen::Vector3d& axis, double angle) {
    double* T = t.data();
    auto mix = [T](int i, int j, double c, double s) {  // columns i, j turn by (c, s)
        for (int r = 0; r < 3; ++r) {
            const double x = T[4 * i + r], y = T[4 * j + r];
            T[4 * i + r] = c * x + s * y;
            T[4 * j + r] = c * y - s * x;
        }
    };
    if (axis.x() == 0.0 && axis.y() == 0.0) {
        const double a = angle * axis.z();
        mix(0, 1, std::cos(a), std::sin(a));
        return;
    }
    if (axis.y() == 0.0 && axis.z() == 0.0) {
        const double a = angle * axis.x();
        mix(1, 2, std::cos(a), std::sin(a));
        return;
    }
    if (axis.x() == 0.0 && axis.z() == 0.0) {
        const double a = angle * axis.y();
        mix(2, 0, std::cos(a), std::sin(a));
        return;
    }
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    double o[9];
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            o[3 * c + r] = T[r] * R(0, c) + T[4 + r] * R(1, c) + T[8 + r] * R(2, c);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            T[4 * c + r] = o[3 * c + r];
}

}  // namespace mex
