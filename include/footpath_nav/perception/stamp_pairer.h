// Pairs two streams by equal stamp (a footpath mask with the cloud registered to its image), as
// message_filters' ExactTime does, but forgets by arrival order instead of by stamp. When time goes
// back (a looping bag, a restarted simulator) ExactTime keeps what was stamped after the new time
// and drops every newer arrival instead, so once queue_size such entries wait it pairs nothing
// again; here an unpaired entry is gone after queue_size newer arrivals on its side, whatever
// the clock did.
//
// With in_order (each stream arrives in stamp order: one camera, one segmenter that keeps the
// frames' order) an arrival stamped t also drops the other side's entries stamped before t: their
// partner would have come before it. Then what waits is bounded by the latency between the two
// streams, not by queue_size (40 clouds of 3 MB at 4x replay otherwise).
//
// expectFirst says a First is coming (the segmenter has started on that image). A segmenter that
// falls behind skips images; in order, a Second older than the newest expected First and not
// expected itself can never pair: it goes at once, not when the next First arrives. Then what
// waits is what is in segmentation and what came since it started, not the whole latency's worth.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <stdexcept>
#include <utility>

namespace footpath_nav {

template <class First, class Second>
class StampPairer {
 public:
  explicit StampPairer(std::size_t queue_size, bool in_order = false) : queue_size_(queue_size), in_order_(in_order) {
    if (queue_size == 0) throw std::invalid_argument("StampPairer: queue_size must be >= 1");
  }

  // The waiting Second of this stamp (then it stops waiting), or none (then `first` waits).
  std::optional<Second> addFirst(std::int64_t stamp, First first) {
    if (in_order_)
      expected_.erase(std::remove_if(expected_.begin(), expected_.end(), [&](std::int64_t e) { return e <= stamp; }),
                      expected_.end());
    return add(stamp, std::move(first), firsts_, seconds_);
  }
  std::optional<First> addSecond(std::int64_t stamp, Second second) {
    if (cannotPair(stamp)) {
      ++dropped_;
      return std::nullopt;
    }
    return add(stamp, std::move(second), seconds_, firsts_);
  }
  // A First of this stamp is on its way (only with in_order; ignored otherwise).
  void expectFirst(std::int64_t stamp) {
    if (!in_order_) return;
    expected_.push_back(stamp);
    while (expected_.size() > queue_size_) expected_.pop_front();
    newest_expected_ = std::max(newest_expected_.value_or(stamp), stamp);
    const auto before = seconds_.size();
    seconds_.erase(std::remove_if(seconds_.begin(), seconds_.end(), [&](const auto& e) { return cannotPair(e.first); }),
                   seconds_.end());
    dropped_ += before - seconds_.size();
  }

  void clear() { firsts_.clear(), seconds_.clear(), expected_.clear(), newest_expected_.reset(); }
  std::size_t waitingFirsts() const { return firsts_.size(); }
  std::size_t waitingSeconds() const { return seconds_.size(); }
  // The sum of size(second) over the waiting Seconds (e.g. the bytes of the clouds held).
  template <class Size>
  std::size_t waitingSecondsSize(Size size) const {
    std::size_t total = 0;
    for (const auto& e : seconds_) total += size(e.second);
    return total;
  }
  // Entries forgotten unpaired (their partner never came within queue_size arrivals).
  std::size_t dropped() const { return dropped_; }

 private:
  template <class T, class Partner>
  std::optional<Partner> add(std::int64_t stamp, T value, std::deque<std::pair<std::int64_t, T>>& mine,
                             std::deque<std::pair<std::int64_t, Partner>>& theirs) {
    if (in_order_) {
      const auto before = theirs.size();
      theirs.erase(std::remove_if(theirs.begin(), theirs.end(), [&](const auto& e) { return e.first < stamp; }),
                   theirs.end());
      dropped_ += before - theirs.size();
    }
    for (auto it = theirs.begin(); it != theirs.end(); ++it) {
      if (it->first != stamp) continue;
      std::optional<Partner> partner(std::move(it->second));
      theirs.erase(it);
      return partner;
    }
    // A repeated stamp (the same frame again, or a loop's copy of it) replaces the older one.
    for (auto it = mine.begin(); it != mine.end(); ++it)
      if (it->first == stamp) {
        mine.erase(it);
        ++dropped_;
        break;
      }
    mine.emplace_back(stamp, std::move(value));
    while (mine.size() > queue_size_) mine.pop_front(), ++dropped_;
    return std::nullopt;
  }

  // A Second stamped before the newest expected First, whose own First is not expected.
  bool cannotPair(std::int64_t stamp) const {
    return newest_expected_ && stamp < *newest_expected_ &&
           std::find(expected_.begin(), expected_.end(), stamp) == expected_.end();
  }

  std::size_t queue_size_;
  bool in_order_;
  std::deque<std::int64_t> expected_;
  std::optional<std::int64_t> newest_expected_;
  std::deque<std::pair<std::int64_t, First>> firsts_;
  std::deque<std::pair<std::int64_t, Second>> seconds_;
  std::size_t dropped_ = 0;
};

}  // namespace footpath_nav
