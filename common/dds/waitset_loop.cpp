#include "common/dds/waitset_loop.hpp"

#include <algorithm>

#include <fastdds/dds/core/condition/StatusCondition.hpp>

#include "common/dds/dds_error.hpp"
#include "common/dds/qos.hpp"

namespace lamas::dds {

namespace fdds = eprosima::fastdds::dds;

bool ReadySet::contains(const ReaderBase& reader) const {
  return std::find(readers.begin(), readers.end(), &reader.native()) != readers.end();
}

WaitSetLoop::WaitSetLoop() {
  CheckReturn(waitset_.attach_condition(guard_), "attach the stop guard to a WaitSet");
}

WaitSetLoop::~WaitSetLoop() {
  fdds::ConditionSeq attached;
  waitset_.get_conditions(attached);
  for (fdds::Condition* condition : attached) waitset_.detach_condition(*condition);
}

void WaitSetLoop::attach(const ReaderBase& reader) {
  CheckReturn(waitset_.attach_condition(reader.native().get_statuscondition()),
              "attach a reader of '" + reader.native().get_topicdescription()->get_name() +
                  "' to a WaitSet");
}

void WaitSetLoop::detach(const ReaderBase& reader) {
  waitset_.detach_condition(reader.native().get_statuscondition());
}

ReadySet WaitSetLoop::wait(std::chrono::nanoseconds timeout) {
  ReadySet ready;
  if (stopped()) {
    ready.stopped = true;
    return ready;
  }
  fdds::ConditionSeq active;
  const ReturnCode code = waitset_.wait(active, ToDuration(timeout));
  if (code != ReturnCode::RETCODE_TIMEOUT) CheckReturn(code, "wait on a WaitSet");
  ready.stopped = stopped();
  for (fdds::Condition* condition : active) {
    if (condition == &guard_) continue;
    // Only reader status conditions are attached besides the guard.
    fdds::Entity* entity = static_cast<fdds::StatusCondition*>(condition)->get_entity();
    ready.readers.push_back(static_cast<const fdds::DataReader*>(entity));
  }
  return ready;
}

void WaitSetLoop::stop() {
  stopped_.store(true);
  guard_.set_trigger_value(true);
}

}  // namespace lamas::dds
