// Tells when time has gone back (a looping bag, a restarted simulator) from what a tf listener
// sees: the clock going back, or a moving frame's transform stamped more than `tolerance` before
// the newest of that frame. The second matters because a looping bag sends the new loop's first
// transforms before its /clock restarts; a listener that looks at the clock only stores them on
// the old timeline and then clears them with it.
#pragma once

#include <map>
#include <stdexcept>
#include <string>

namespace footpath_nav {

class TimeJumpDetector {
 public:
  explicit TimeJumpDetector(double tolerance = 1.0) : tolerance_(tolerance) {
    if (!(tolerance >= 0)) throw std::invalid_argument("TimeJumpDetector: tolerance must be >= 0 s");
  }

  // One message: the clock now and its moving transforms' (child frame, stamp), in seconds. True
  // when time went back; then what was seen before is forgotten and only this message counts.
  // After a jump the clock is not judged until it has come to the new timeline (within
  // `tolerance` of its newest stamp): the old clock still ticking, or its restart a moment later,
  // is the same jump, not a second one that would clear the new loop's first transforms.
  template <class FrameStamps>
  bool observe(double clock, const FrameStamps& stamps) {
    bool jumped = !settling_ && have_clock_ && clock < last_clock_;
    for (const auto& [frame, stamp] : stamps) {
      const auto it = newest_.find(frame);
      if (it != newest_.end() && stamp + tolerance_ < it->second) jumped = true;
    }
    if (jumped) newest_.clear(), settling_ = true, ++jumps_;
    last_clock_ = clock, have_clock_ = true;
    for (const auto& [frame, stamp] : stamps) {
      auto [it, fresh] = newest_.emplace(frame, stamp);
      if (!fresh && stamp > it->second) it->second = stamp;
    }
    if (settling_)
      for (const auto& entry : newest_)
        if (clock <= entry.second + tolerance_) settling_ = false;
    return jumped;
  }

  unsigned jumps() const { return jumps_; }

 private:
  double tolerance_;
  std::map<std::string, double> newest_;  // per child frame
  double last_clock_ = 0;
  bool have_clock_ = false;
  bool settling_ = false;  // time went back and the clock has not come to the new timeline yet
  unsigned jumps_ = 0;
};

}  // namespace footpath_nav
