#include "core/calib/axis_map.hpp"

#include <Eigen/LU>
#include <cctype>
#include <cmath>

namespace sins::calib {

std::optional<Eigen::Matrix3d> parseAxisMap(const std::string& text, std::string* error) {
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  int row = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == ',' || c == ' ') {
      ++i;
      continue;
    }
    if ((c != '+' && c != '-') || i + 1 >= text.size() || row > 2) {
      break;
    }
    const char axis = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i + 1])));
    if (axis < 'x' || axis > 'z') {
      break;
    }
    P(row++, axis - 'x') = c == '+' ? 1.0 : -1.0;
    i += 2;
  }
  if (i != text.size() || row != 3 || !isSignedPermutation(P)) {
    *error = "axis map '" + text +
             "' must name each sensor axis once with a sign, one per body axis, e.g. "
             "\"+y,-x,+z\" (body x = sensor +y, body y = sensor -x, body z = sensor +z)";
    return std::nullopt;
  }
  // Both chips are right-handed, so a mounting is a rotation; a mirror image is a sign typo.
  if (P.determinant() < 0.0) {
    *error = "axis map '" + text +
             "' is a mirror image (determinant -1), which no mounting of a right-handed "
             "magnetometer gives: one sign is wrong, e.g. \"+y,-x,+z\" rather than \"+y,-x,-z\"";
    return std::nullopt;
  }
  return P;
}

bool isSignedPermutation(const Eigen::Matrix3d& P) {
  for (int r = 0; r < 3; ++r) {
    int in_row = 0;
    int in_col = 0;
    for (int c = 0; c < 3; ++c) {
      if (P(r, c) != 0.0) {
        in_row += std::abs(P(r, c)) == 1.0 ? 1 : 10;
      }
      if (P(c, r) != 0.0) {
        in_col += std::abs(P(c, r)) == 1.0 ? 1 : 10;
      }
    }
    if (in_row != 1 || in_col != 1) {
      return false;
    }
  }
  return true;
}

std::string axisMapText(const Eigen::Matrix3d& P) {
  std::string s;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (P(r, c) != 0.0) {
        s += (r ? "," : "");
        s += P(r, c) > 0.0 ? '+' : '-';
        s += static_cast<char>('x' + c);
      }
    }
  }
  return s;
}

std::optional<Eigen::Matrix3d> nearestSignedPermutation(const Eigen::Matrix3d& R) {
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  for (int r = 0; r < 3; ++r) {
    Eigen::Index c = 0;
    R.row(r).cwiseAbs().maxCoeff(&c);
    P(r, c) = R(r, c) > 0.0 ? 1.0 : -1.0;
  }
  if (!isSignedPermutation(P)) {
    return std::nullopt;
  }
  return P;
}

}  // namespace sins::calib
