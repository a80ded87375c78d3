#ifndef HONGSIM_FSW_PLUGIN_ABI_H_
#define HONGSIM_FSW_PLUGIN_ABI_H_
/* The flight-software plugin ABI (DESIGN §3 "Plugin").
 *
 * MuJoCo 2.2.2 has no engine plugins, so a hongsim plugin is a flight-software module in a
 * shared library behind this small C ABI, selected by name (`mixer: sea` loads
 * libhongsim_mixer_sea.so, src/fsw/plugin_loader.h). It is modelled on MuJoCo 3's mjpPlugin
 * so that a later port to engine plugins is a thin adapter:
 *
 *   mjpPlugin                          hsPlugin
 *   name                               name
 *   attributes / nattribute            config_keys / n_config_keys (all required)
 *   init(m, d, instance)               create(config) -> instance
 *   destroy(d, instance)               destroy(instance)
 *   reset(m, state, data, instance)    reset(instance)
 *   compute(m, d, instance, cap)       step(instance, input, output)
 *
 * Plain C, fixed sizes (2 rotors, 2 elevons), no heap in step. Frames and signs are the
 * paper's (DESIGN §4.1): body x normal to the main wing, y along the span (rotor 1 and
 * elevon 1 on +y), z towards the tail; thrust along -z.
 *
 * Every plugin library exports exactly one entry point:
 *     extern "C" const hsPlugin* hongsim_plugin(void);
 * returning a pointer to a static descriptor with abi_version == HS_PLUGIN_ABI_VERSION.
 */

#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bump on any change of a struct below or of the semantics of a field. */
#define HS_PLUGIN_ABI_VERSION 1

#define HS_NUM_ROTORS 2
#define HS_NUM_ELEVONS 2

#if defined(_WIN32)
#define HS_PLUGIN_EXPORT __declspec(dllexport)
#else
#define HS_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

/* Named configuration values for create(). Values come from the model's MJCF <custom>
 * numerics and the scenario (the host merges them; the scenario wins). The host has already
 * checked that exactly the keys the plugin declares are present; the plugin validates the
 * values and reports problems through hsConfigError. Valid only during create(). */
typedef struct hsConfig {
  int n;                                   /* number of entries */
  const char* const* keys;                 /* n keys */
  const double* values;                    /* n values */
  void (*report_error)(void* context, const char* message); /* may be NULL */
  void* error_context;
} hsConfig;

/* Looks a key up: returns 1 and writes *value if found, 0 otherwise. */
static inline int hsConfigGet(const hsConfig* config, const char* key, double* value) {
  int i;
  if (!config || !key) return 0;
  for (i = 0; i < config->n; ++i) {
    if (config->keys[i] && strcmp(config->keys[i], key) == 0) {
      if (value) *value = config->values[i];
      return 1;
    }
  }
  return 0;
}

/* Reports a configuration error to the host (the message is copied). */
static inline void hsConfigError(const hsConfig* config, const char* message) {
  if (config && config->report_error) config->report_error(config->error_context, message);
}

/* What the rate controller asks the mixer for, once per mixer tick (1 kHz). */
typedef struct hsMixerInput {
  double time;                          /* s, simulated time of this tick */
  double thrust;                        /* f, N: desired collective thrust along -z_B */
  double torque[3];                     /* tau_B, N m: desired torque about body x, y, z */
  /* Rotor angle theta_i, rad, extrapolated to this tick: angle of rotor i's positive blade
   * from body x about the thrust axis (-z_B), the common motor frame of both rotors. It
   * increases for the CCW rotor 1 and decreases for the CW rotor 2; any multiple of 2 pi. */
  double rotor_angle[HS_NUM_ROTORS];
  double rotor_speed[HS_NUM_ROTORS];    /* rad/s, d(theta_i)/dt in the same frame (signed) */
  double battery_voltage;               /* V, measured; <= 0: unknown (no compensation) */
} hsMixerInput;

/* What the mixer commands, with the decomposition and saturation for logs and the rate
 * controller's anti-windup. */
typedef struct hsMixerOutput {
  double throttle[HS_NUM_ROTORS];       /* U_i, 0..1, to ESC i (DShot) */
  double servo[HS_NUM_ELEVONS];         /* elevon j hinge angle command, rad (MJCF joint sign) */
  /* Decomposition, eq. (1)-(3): U_i = C_i + A_i cos(theta_i - phi_i + s_i gamma0). */
  double nominal[HS_NUM_ROTORS];        /* C_i, throttle */
  double amplitude[HS_NUM_ROTORS];      /* A_i >= 0, throttle */
  double phase[HS_NUM_ROTORS];          /* phi_i, rad */
  double deflection[HS_NUM_ELEVONS];    /* delta_j, rad, paper convention (+ = +yaw moment) */
  /* Wrench the commands deliver through the mixer's own effectiveness model, and what
   * could not be delivered (desired - allocated), as PX4's control_allocator_status. */
  double allocated_thrust;              /* N */
  double allocated_torque[3];           /* N m */
  /* Saturation flags (0/1), PX4 convention: saturated_positive[k] = the demand on torque
   * axis k was clipped because more positive torque was unavailable, so a rate integrator
   * must not grow further in the positive direction; likewise negative. */
  int torque_saturated_positive[3];
  int torque_saturated_negative[3];
  /* +1: less thrust delivered than demanded (upper limit, or thrust given up for roll and
   * pitch authority); -1: more than demanded (a negative demand); 0: not saturated. */
  int thrust_saturated;
} hsMixerOutput;

typedef struct hsPlugin {
  int abi_version;                      /* HS_PLUGIN_ABI_VERSION of the plugin's build */
  const char* name;                     /* "sea", "cea": must match the library name */
  const char* const* config_keys;       /* every key the plugin needs (all required) */
  int n_config_keys;
  /* New instance from a configuration; NULL on invalid values (reported via hsConfigError). */
  void* (*create)(const hsConfig* config);
  void (*destroy)(void* instance);
  /* Back to the state right after create (a new flight). */
  void (*reset)(void* instance);
  /* One mixer tick. Must not allocate, block or keep pointers to its arguments. */
  void (*step)(void* instance, const hsMixerInput* input, hsMixerOutput* output);
} hsPlugin;

/* Signature of the entry point every plugin library exports as "hongsim_plugin". */
typedef const hsPlugin* (*hsPluginEntry)(void);
#define HS_PLUGIN_ENTRY_SYMBOL "hongsim_plugin"

#ifdef __cplusplus
}  /* extern "C" */
#endif

#endif  /* HONGSIM_FSW_PLUGIN_ABI_H_ */
