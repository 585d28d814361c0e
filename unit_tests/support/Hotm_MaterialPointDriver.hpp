#pragma once
// One material point driven through a stress model by a prescribed F(t), T(t) and liquid fraction, with the
// model's state fields held as the framework holds them (the value at t_n read, the value at t_n+1 written,
// committed by step()). For the material-point tests of the stress models.
#include <Eigen/Dense>

#include <memory>
#include <vector>

#include "materials/Hotm_StressModel.hpp"

namespace hotm::test {

class MaterialPointDriver {
 public:
  using Mat3 = Eigen::Matrix3d;
  struct Result {
    Mat3 sigma;
    double waveSpeed = 0, viscosity = 0, dissipation = 0, energy = 0;
  };

  MaterialPointDriver(std::unique_ptr<StressModel> model, double referenceDensity)
      : model_(std::move(model)), rho0_(referenceDensity) {
    for (const PointFieldSpec& f : model_->stateFields()) {
      std::vector<double> v(f.components, 0.0);
      for (std::size_t c = 0; c < f.initial.size(); ++c) v[c] = f.initial[c];
      old_.push_back(v);
    }
    now_ = old_;
  }

  // The state at t_n+1 for F, T and f_l without accepting the step (the state at t_n is kept).
  // ceiling: the liquid's wave-speed ceiling; solidCeiling the solid's (< 0: the same).
  Result evaluate(const Mat3& F, double T, double liquidFraction, double dt, double ceiling = 0.0,
                  double solidCeiling = -1.0) {
    const Mat3 dF = F * Fold_.inverse();
    double f[9], df[9], sigma[9];
    store(F, f);
    store(dF, df);
    const double rho = rho0_ / F.determinant(), h = 1e-5;
    StressUpdateInput in;
    in.count = 1;
    in.F = f;
    in.dF = df;
    in.temperature = &T;
    in.liquidFraction = &liquidFraction;
    in.density = &rho;
    in.spacing = &h;
    in.dt = dt;
    in.waveSpeedCeiling = ceiling;
    in.solidWaveSpeedCeiling = solidCeiling < 0 ? ceiling : solidCeiling;
    StressModelState st;
    for (std::size_t k = 0; k < old_.size(); ++k) {
      st.old.push_back(old_[k].data());
      st.now.push_back(now_[k].data());
    }
    Result r;
    StressUpdateOutput out;
    out.stress = sigma;
    out.waveSpeed = &r.waveSpeed;
    out.viscosity = &r.viscosity;
    out.dissipation = &r.dissipation;
    out.energy = &r.energy;
    model_->update(in, st, out);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.sigma(i, j) = sigma[3 * i + j];
    return r;
  }
  // evaluate() and accept: F and the state become those at t_n.
  Result step(const Mat3& F, double T, double liquidFraction, double dt, double ceiling = 0.0) {
    const Result r = evaluate(F, T, liquidFraction, dt, ceiling);
    old_ = now_;
    Fold_ = F;
    return r;
  }

  // A state field's value at t_n (after step(): the accepted one).
  const std::vector<double>& state(std::size_t k) const { return old_[k]; }
  std::vector<double>& mutableState(std::size_t k) { return old_[k]; }
  const StressModel& model() const { return *model_; }

 private:
  static void store(const Mat3& m, double* a) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a[3 * i + j] = m(i, j);
  }
  std::unique_ptr<StressModel> model_;
  double rho0_;
  Mat3 Fold_ = Mat3::Identity();
  std::vector<std::vector<double>> old_, now_;
};

}  // namespace hotm::test
