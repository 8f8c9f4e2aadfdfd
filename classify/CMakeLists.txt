# Classification of time series: no Bullet, no robot; FFTW, nanoflann, Eigen. In rooms, each
# including only the rooms before it (tests/layout_check.cmake): signal < embedding < exponents
# < model_tests < labels < testing.
add_library(snake_classify
  # signal/: what the series itself shows: spectra and their lines, ranks, stationarity, the 0-1 test
  signal/fft.cpp
  signal/spectrum.cpp
  signal/spectral_lines.cpp
  signal/ranks.cpp
  signal/stationarity.cpp
  signal/zero_one.cpp
  # embedding/: the delay embedding and its neighbours (the kd-tree private), the noise estimate and the surrogate tests in it
  embedding/embedding.cpp
  embedding/noise.cpp
  embedding/surrogates.cpp
  # exponents/: the largest Lyapunov exponent from data: divergence, local maps, the global model
  exponents/lyapunov.cpp
  exponents/jacobians.cpp
  exponents/global_model.cpp
  # model_tests/: tests of a fully observed system (a twin system): Benettin, cross distance, the reference flows
  model_tests/benettin.cpp
  model_tests/cross_distance.cpp
  model_tests/reference_flows.cpp
  # labels/: the labels: their table, the stages that decide them, series and multivariate classification, the evidence report
  labels/label.cpp
  labels/label_stages.cpp
  labels/classify.cpp
  labels/multivariate.cpp
  labels/evidence_report.cpp
  # testing/: the published flows of the benchmark (the reference series are a header-only fixture here too)
  testing/published_flows.cpp
)
add_library(snakesweep::classify ALIAS snake_classify)
# FFTW and Eigen only inside: no public header includes them
target_link_libraries(snake_classify PUBLIC snake_base PRIVATE PkgConfig::FFTW3 Eigen3::Eigen $<BUILD_INTERFACE:snake_warnings>)
