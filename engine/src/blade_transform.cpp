#include "blade_transform.h"

#include <cmath>

#include "indicial/cascade.h"

namespace indicial::detail {

BladeTransform::BladeTransform(int blades)
    : blades_(blades),
      fft_(Eigen::FFT<double>::impl_type(),
           static_cast<Eigen::FFT<double>::Flag>(Eigen::FFT<double>::HalfSpectrum |
                                                 Eigen::FFT<double>::Unscaled)) {
  const int count = ibpa_count();
  for (int l = 0; l < count; ++l) multiplicity_.push_back(l == 0 || 2 * l == blades ? 1.0 : 2.0);
  if (blades <= kLargestDirect) {
    for (int l = 0; l < count; ++l) {
      for (int n = 0; n < blades; ++n) {
        twiddle_.push_back(std::polar(1.0, -2.0 * kPi * ((l * n) % blades) / blades));
      }
    }
  } else {
    // Plans and scratch buffers are built on first use: do it here, outside any time loop.
    std::vector<double> x(blades, 0.0);
    std::vector<Complex> waves(count);
    forward(x.data(), waves.data());
    inverse(waves.data(), x.data());
  }
}

void BladeTransform::forward(const double* blade_values, Complex* wave_amplitudes) {
  const int count = ibpa_count();
  const double scale = 1.0 / blades_;
  if (blades_ <= kLargestDirect) {
    for (int l = 0; l < count; ++l) {
      const Complex* w = &twiddle_[l * blades_];
      Complex sum = 0.0;
      for (int n = 0; n < blades_; ++n) sum += blade_values[n] * w[n];
      wave_amplitudes[l] = sum * scale;
    }
    return;
  }
  fft_.fwd(wave_amplitudes, blade_values, blades_);
  for (int l = 0; l < count; ++l) wave_amplitudes[l] *= scale;
}

void BladeTransform::inverse(const Complex* wave_amplitudes, double* blade_values) {
  const int count = ibpa_count();
  if (blades_ <= kLargestDirect) {
    for (int n = 0; n < blades_; ++n) {
      double sum = 0.0;
      for (int l = 0; l < count; ++l) {
        const Complex w = twiddle_[l * blades_ + n];  // conj(w) = exp(+j n beta_l)
        sum += multiplicity_[l] *
               (wave_amplitudes[l].real() * w.real() + wave_amplitudes[l].imag() * w.imag());
      }
      blade_values[n] = sum;
    }
    return;
  }
  fft_.inv(blade_values, wave_amplitudes, blades_);
}

}  // namespace indicial::detail
