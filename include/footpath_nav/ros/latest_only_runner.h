// Runs the newest item offered on a callback queue (a nodelet's), one at a time: an item offered
// while another still waits replaces it. A cheap intake callback can hand heavy work over without
// blocking and without a backlog: were the work done in the intake callback, the subscriber queues
// would hold every cloud that arrives meanwhile (40 of 3 MB a second in a 4x replay).
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <utility>

#include <boost/make_shared.hpp>
#include <ros/callback_queue_interface.h>

namespace footpath_nav {

template <class Item>
class LatestOnlyRunner {
 public:
  LatestOnlyRunner(ros::CallbackQueueInterface* queue, std::function<void(Item&)> work)
      : queue_(queue), work_(std::move(work)) {}
  // Waits for a run in progress, and drops the one pending.
  ~LatestOnlyRunner() { queue_->removeByID(id()); }
  LatestOnlyRunner(const LatestOnlyRunner&) = delete;
  LatestOnlyRunner& operator=(const LatestOnlyRunner&) = delete;

  void offer(Item item) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::move(item);
    if (scheduled_) return;
    scheduled_ = true;
    queue_->addCallback(boost::make_shared<Call>(this), id());
  }

 private:
  struct Call : ros::CallbackInterface {
    explicit Call(LatestOnlyRunner* runner) : runner(runner) {}
    CallResult call() override {
      runner->run();
      return Success;
    }
    LatestOnlyRunner* runner;
  };

  void run() {
    std::optional<Item> item;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      item.swap(pending_);
      scheduled_ = false;
    }
    if (item) work_(*item);
  }

  std::uint64_t id() const { return std::uint64_t(reinterpret_cast<std::uintptr_t>(this)); }

  ros::CallbackQueueInterface* queue_;
  std::function<void(Item&)> work_;
  std::mutex mutex_;
  std::optional<Item> pending_;
  bool scheduled_ = false;
};

}  // namespace footpath_nav
