#pragma once

namespace srps::app {

// data/robots/hand.yaml as it was at build time: the hand commands use unless given --hand.
const char* embeddedHandDescription();

}  // namespace srps::app
