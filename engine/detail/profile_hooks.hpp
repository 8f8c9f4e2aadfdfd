// Bullet's profile zones go to the engine's hooks (engine/stage_profile.cpp): nothing unless
// a benchmark turns the stage profile on. Installed once, before any world steps.
#pragma once

namespace snake::detail {

void install_profile_hooks();

}  // namespace snake::detail
