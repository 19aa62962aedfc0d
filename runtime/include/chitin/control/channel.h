// Transmission channels: what happens to a signal between the simulation and
// a controller (INPUTVAR) or between a controller and its target (OUTPUTVAR).
//
// A channel is advanced once per simulation tick with the current source
// value x and yields the delivered value. The stages, in this fixed order
// (docs/channels.md gives each equation):
//
//   1. lowpass     f += (1 - exp(-h / tau)) (x - f)         every tick, h = time step
//   2. sample      at ticks k = 0, m, 2m, ... (m = sample_period / h), else hold
//   3. gain, bias  y = gain * f + bias                        at a sample
//   4. noise       y += U(-a, a)  or  y += a N(0, 1)          at a sample
//   5. resolution  y = r * round(y / r)                       at a sample
//   6. limits      y = min(max(y, lower), upper)              at a sample
//   7. dropout     with probability p the sample is lost: the held value stays
//   8. delay       the held value of tick k is delivered at tick k + D, D = round(delay / h)
//
// Before the first sample has travelled through the delay line, the channel
// delivers its first sample (as if the signal had been at rest before t = 0).
//
// The stage code lives once, in ChannelStages; the delay line is the only part
// that differs between Channel<N> (capacity fixed at compile time, for
// generated code) and RuntimeChannel (sized once when configured).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "chitin/control/random.h"

namespace chitin::control {

enum class NoiseModel { None, Uniform, Gaussian };
const char* noiseModelName(NoiseModel model);                   // "none", "uniform", "gaussian"
std::optional<NoiseModel> parseNoiseModel(std::string_view name);  // the same names

/// The properties of one channel, as written in a controller stub.
struct ChannelSpec {
  std::string path;            // full dotted path ("robot1.jointbrain.angle"); names the noise streams
  double sample_period = 0;    // s; the stub's `samplerate` (a period, as in the paper); 0 = every tick
  double delay = 0;            // s; rounded to whole ticks (a warning says so)
  NoiseModel noise = NoiseModel::None;
  double noise_amplitude = 0;  // uniform: half-width a; gaussian: standard deviation a
  double bias = 0;
  double gain = 1;
  double resolution = 0;       // quantisation step; 0 = off
  double lower = -std::numeric_limits<double>::infinity();  // saturation limits
  double upper = std::numeric_limits<double>::infinity();
  double dropout = 0;          // probability in [0, 1) that a sample is lost
  double lowpass = 0;          // time constant tau, s; 0 = off
};

/// The spec turned into tick counts for one time step.
struct ChannelTiming {
  int sample_ticks = 1;       // m: a sample every m ticks
  int delay_ticks = 0;        // D
  double lowpass_alpha = 1;   // 1 - exp(-h / tau), 1 when off
};

/// Result of checking a spec: error (unusable) or warning (delay rounded).
struct ChannelCheck {
  ChannelTiming timing;
  std::string error;
  std::string warning;
  bool bad_delay = false;  // the error is about the delay (too long)
  bool ok() const { return error.empty(); }
};

/// Longest channel delay, in time steps: 2^20 (1,048,576; 17.5 min at 1 ms).
/// The general runtime keeps a ring of D + 1 values per channel (8 MiB at
/// most), generated code one of D / m + 1; a longer delay is an error.
constexpr int kMaxDelayTicks = 1 << 20;

/// Validates `spec` for time step h: sample period a whole multiple of h (at
/// most kMaxPeriodTicks), delay >= 0 and at most kMaxDelayTicks (rounded to
/// ticks with a warning when not whole), amplitude,
/// resolution, tau >= 0, lower <= upper, dropout in [0, 1). Messages name spec.path.
ChannelCheck checkChannel(const ChannelSpec& spec, double timestep);

/// n if duration / timestep is within 1e-9 (relative) of the whole number n >= 0.
std::optional<long> wholeTicks(double duration, double timestep);

/// Stages 1-7. Plain data after configure(); advancing never allocates.
class ChannelStages {
 public:
  /// Sets the parameters and seeds both streams from (seed, spec.path); resets.
  void configure(const ChannelSpec& spec, const ChannelTiming& timing, std::uint64_t seed) {
    timing_ = timing;
    gain_ = spec.gain;
    bias_ = spec.bias;
    noise_ = spec.noise_amplitude > 0 ? spec.noise : NoiseModel::None;
    amplitude_ = spec.noise_amplitude;
    resolution_ = spec.resolution;
    lower_ = spec.lower;
    upper_ = spec.upper;
    dropout_ = spec.dropout;
    lowpass_ = spec.lowpass > 0;
    limited_ = !(lower_ == -std::numeric_limits<double>::infinity() && upper_ == std::numeric_limits<double>::infinity());
    affine_ = noise_ == NoiseModel::None && !(resolution_ > 0) && !limited_ && !(dropout_ > 0);
    noise_key_ = streamKey(seed, spec.path, "noise");
    dropout_key_ = streamKey(seed, spec.path, "dropout");
    reset();
  }

  /// Back to the state before the first tick; the streams restart.
  void reset() {
    noise_rng_.seed(noise_key_);
    dropout_rng_.seed(dropout_key_);
    countdown_ = 0;
    primed_ = false;
    filtered_ = 0;
    held_ = 0;
  }

  /// Advances one tick with source value x; returns the held value (stage 7 output).
  double advance(double x) {
    if (!primed_ || !lowpass_)
      filtered_ = x;
    else
      filtered_ += timing_.lowpass_alpha * (x - filtered_);
    if (countdown_ == 0) {
      countdown_ = timing_.sample_ticks;
      takeSample();
    }
    --countdown_;
    primed_ = true;
    return held_;
  }

  /// For a caller that keeps its own sample clock (the scheduler): the same as
  /// advance(x) on a sample tick of a channel without lowpass, except that the
  /// internal countdown is left alone. Between sample ticks such a channel
  /// needs no call at all: its held value does not change.
  double sampleAt(double x) {
    filtered_ = x;
    takeSample();
    primed_ = true;
    return held_;
  }

  const ChannelTiming& timing() const { return timing_; }
  /// True when there is a lowpass stage: advance() must then see every tick.
  bool hasLowpass() const { return lowpass_; }
  /// True when stages 3-7 reduce to `gain * x + bias` (no noise, resolution,
  /// limits or dropout): sampleAt(x) then returns exactly gain() * x + bias().
  bool affine() const { return affine_; }
  double gain() const { return gain_; }
  double bias() const { return bias_; }
  long samples() const { return samples_; }  // sample instants so far (lost ones included)

 private:
  // Stages 3-7 at a sample instant, from filtered_.
  void takeSample() {
    double y = gain_ * filtered_ + bias_;
    if (noise_ == NoiseModel::Uniform)
      y += noise_rng_.symmetric(amplitude_);
    else if (noise_ == NoiseModel::Gaussian)
      y += amplitude_ * noise_rng_.gaussian();
    if (resolution_ > 0) y = resolution_ * std::round(y / resolution_);
    if (limited_) y = y < lower_ ? lower_ : (y > upper_ ? upper_ : y);
    // One dropout draw per sample whether or not it is used; the very first
    // sample cannot be lost (there is nothing to hold yet).
    const bool lost = dropout_ > 0 && dropout_rng_.uniform() < dropout_ && primed_;
    if (!lost) held_ = y;
    ++samples_;
  }

  ChannelTiming timing_;
  double gain_ = 1, bias_ = 0, amplitude_ = 0, resolution_ = 0;
  double lower_ = -std::numeric_limits<double>::infinity(), upper_ = std::numeric_limits<double>::infinity();
  double dropout_ = 0;
  bool lowpass_ = false, limited_ = false, affine_ = true;
  NoiseModel noise_ = NoiseModel::None;
  std::uint64_t noise_key_ = 0, dropout_key_ = 0;
  Xoshiro256 noise_rng_, dropout_rng_;
  int countdown_ = 0;
  bool primed_ = false;
  double filtered_ = 0, held_ = 0;
  long samples_ = 0;
};

/// Fixed storage of N + 1 values: delays of up to N ticks.
template <int N>
struct FixedDelayStorage {
  static_assert(N >= 0, "delay capacity must be >= 0");
  static constexpr bool kFixed = true;
  std::array<double, N + 1> values{};
};

/// Storage sized once by setDelay().
struct DynamicDelayStorage {
  static constexpr bool kFixed = false;
  std::vector<double> values = std::vector<double>(1, 0.0);
};

/// A ring of the last D + 1 pushed values; back(j) is the value pushed j pushes ago.
template <class Storage>
class BasicDelayLine {
 public:
  /// Sets D; false if the fixed capacity is too small. Dynamic storage
  /// allocates here (configuration time), never in push().
  bool setDelay(int ticks) {
    if (ticks < 0) return false;
    if constexpr (Storage::kFixed) {
      if (ticks + 1 > static_cast<int>(storage_.values.size())) return false;
    } else {
      storage_.values.assign(static_cast<std::size_t>(ticks) + 1, 0.0);
    }
    delay_ = ticks;
    size_ = ticks + 1;
    head_ = 0;
    return true;
  }
  int delay() const { return delay_; }
  static constexpr int capacity() {
    if constexpr (Storage::kFixed)
      return static_cast<int>(std::tuple_size<decltype(Storage::values)>::value) - 1;
    else
      return std::numeric_limits<int>::max();
  }
  void fill(double value) {
    for (int i = 0; i < size_; ++i) storage_.values[static_cast<std::size_t>(i)] = value;
  }
  void push(double value) {
    head_ = head_ + 1 == size_ ? 0 : head_ + 1;
    storage_.values[static_cast<std::size_t>(head_)] = value;
  }
  /// The value pushed j pushes ago (0 = latest), 0 <= j <= delay().
  double back(int j) const {
    int i = head_ - j;
    if (i < 0) i += size_;
    return storage_.values[static_cast<std::size_t>(i)];
  }

 private:
  Storage storage_;
  int delay_ = 0, size_ = 1, head_ = 0;
};

template <int N>
using DelayLine = BasicDelayLine<FixedDelayStorage<N>>;
using DynamicDelayLine = BasicDelayLine<DynamicDelayStorage>;

/// Stages 1-7 followed by the delay line.
template <class Line>
class BasicChannel {
 public:
  /// Checks and applies `spec` for time step h; on error the channel is left
  /// unconfigured (a pass-through). The warning (delay rounded) is in the result.
  ChannelCheck configure(const ChannelSpec& spec, double timestep, std::uint64_t seed) {
    ChannelCheck check = checkChannel(spec, timestep);
    if (!check.ok()) return check;
    if (!line_.setDelay(check.timing.delay_ticks)) {
      check.error = "channel '" + spec.path + "': delay of " + std::to_string(check.timing.delay_ticks) +
                    " ticks exceeds the channel's capacity of " + std::to_string(Line::capacity()) + " ticks";
      return check;
    }
    stages_.configure(spec, check.timing, seed);
    read_offset_ = check.timing.delay_ticks;
    started_ = false;
    return check;
  }

  void reset() {
    stages_.reset();
    started_ = false;
  }

  /// Advances one tick with source value x and returns the delivered value.
  double process(double x) {
    const double held = stages_.advance(x);
    if (!started_) {
      line_.fill(held);
      started_ = true;
    }
    line_.push(held);
    return line_.back(read_offset_);
  }

  /// The value delivered by the last process() call.
  double value() const { return line_.back(read_offset_); }

  /// For a source that is one tick stale (the scheduler runs the consumer
  /// before the producer on a cycle broken by this delay): deliver one push
  /// earlier so the total delay stays exactly D ticks. Needs D >= 1.
  bool compensateStaleSource() {
    if (line_.delay() < 1) return false;
    read_offset_ = line_.delay() - 1;
    return true;
  }

  const ChannelTiming& timing() const { return stages_.timing(); }
  const ChannelStages& stages() const { return stages_; }

 private:
  ChannelStages stages_;
  Line line_;
  int read_offset_ = 0;
  bool started_ = false;
};

/// For generated code: delays of up to MaxDelayTicks ticks, no heap memory.
template <int MaxDelayTicks>
using Channel = BasicChannel<DelayLine<MaxDelayTicks>>;
/// For the general runtime: the delay line is sized when configured.
using RuntimeChannel = BasicChannel<DynamicDelayLine>;

}  // namespace chitin::control
