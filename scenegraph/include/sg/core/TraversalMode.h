#pragma once

namespace sg {

// How a visitor's traverse() treats a Switch: every child, or only those switched on.
enum class TraversalMode { AllChildren, ActiveChildren };

}  // namespace sg
