// FFTW's planner is not thread-safe (fftw_execute is): every plan is made and destroyed under this
// one lock, so that studies can compute spectra on several threads.
#pragma once

#include <mutex>

namespace railsim {

std::mutex& getFftwPlannerMutex();

}  // namespace railsim
