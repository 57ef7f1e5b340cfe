#pragma once

#include "modeling/robots/hand_model.hpp"

namespace srps::modeling {

// data/robots/hand.yaml as it was when srps was built: the hand that commands, programs and
// library users get when they name none, so that planning works from any folder.
const char* builtInHandDescription();

// The built-in hand, read from builtInHandDescription().
HandModel builtInHand();

}  // namespace srps::modeling
