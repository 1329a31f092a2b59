#include "modules/pipeline_tokens.h"

namespace hsvsim::modules {

std::ostream& operator<<(std::ostream& os, const Token& t) {
  static const char* const kNames[] = {"frame_begin", "volume",     "volume_begin",
                                       "triangle",    "volume_end", "frame_end"};
  os << kNames[static_cast<int>(t.kind)];
  if (t.volume) os << " volume " << (t.volume->source ? t.volume->source->id : 0);
  if (t.kind == TokenKind::Triangle) os << " triangle " << t.triangle;
  return os;
}

}  // namespace hsvsim::modules
