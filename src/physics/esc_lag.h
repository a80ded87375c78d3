#pragma once
// Named effect "esc_lag": the ESC's throttle filtering. Firmware that smooths the throttle
// (or a slow input filter) makes the duty it applies follow the command as a first-order
// lag with time constant tau_s, after the command latency of motor_esc. State: the filter
// output, one double per rotor in d->userdata (owned by the Powertrain). tau_s = 0 is off
// and an exact pass-through. Parameter in mjcf/powertrain.xml.
namespace hongsim {

class EscLag {
 public:
  // tau_s >= 0; dt_s > 0 (the physics step).
  EscLag(double tau_s, double dt_s);

  bool on() const { return tau_s_ > 0; }
  double tau_s() const { return tau_s_; }

  // Advances the filter state y over one step with the command u held over it, exactly
  // (exponential solution), and returns the duty averaged over the step — what motor_esc
  // applies for a duty held over dt. Off: returns u, y = u.
  double step(double& y, double u) const {
    if (!on()) return y = u;
    const double y0 = y;
    y = u + (y0 - u) * decay_;
    return u + (y0 - u) * mean_decay_;
  }

 private:
  double tau_s_;
  double decay_ = 0;       // exp(-dt/tau)
  double mean_decay_ = 0;  // (tau/dt) (1 - exp(-dt/tau)): the mean of exp(-t/tau) over the step
};

}  // namespace hongsim
