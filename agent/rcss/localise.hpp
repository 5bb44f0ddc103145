// Self-localisation from one see message: a weighted least-squares fit (Gauss-Newton, Eigen)
// of position and head direction to every visible landmark's distance and direction and to
// the visible touch lines, each residual weighted by the variance of the see noise model.
#pragma once

#include <span>

#include "rcss/messages.hpp"

namespace rcss {

enum class SeeNoise : std::uint8_t { Quantised, Gaussian };

struct NoiseModel {
  SeeNoise kind = SeeNoise::Quantised;
  double land_qstep = 0.01;          // server quantize_step_l
  double land_dist_rate = 0.00125;   // player_type land_dist_noise_rate (gaussian_see)
  double land_focus_rate = 0.00125;  // land_focus_dist_noise_rate
  double direction_sd_deg = 0.2887;  // integer rounding: uniform +-0.5 degrees
  double distance_sd(double d) const;
};

// A pose in server coordinates; `head` is the global head direction in degrees.
struct Pose {
  double x = 0, y = 0, head = 0;
};

struct Fix {
  bool ok = false;
  Pose pose;
  double sd_position = 0;  // metres, from the fit's covariance (both axes together)
  double sd_head = 0;      // degrees
  int landmarks = 0, lines = 0;
  bool used_prior = false;
};

struct Prior {
  Pose pose;
  double sd_position, sd_head;
};

// `prior` (the pose predicted from the last fix) is used only when the landmarks alone do not
// determine the pose well (fewer than three), and dropped when they contradict it.
Fix localise(std::span<const SeenObject> objects, const NoiseModel& noise, const Prior* prior);

double normalize_deg(double a);  // to (-180, 180]

}  // namespace rcss
