#pragma once
// Lanes: channels that travel on LCM URLs of their own. LCM's udpm provider
// delivers every message of a multicast group to every socket of the group,
// and each process then drops in user space what it has not subscribed: in a
// lockstep run, every process woke for every module's acknowledgement of
// every tick, which only the clock source reads. On a lane, a message
// reaches only the processes that joined it: those that subscribe to one of
// its channels (publishing joins nothing).
//
// A lane is the same group on another port (7667 -> 7668), so a run in its
// own network namespace or on several hosts keeps working unchanged. Order
// is kept per URL only: a lane holds what its reader must see in the order
// it was sent (bus_lanes.cpp says which channels and why). Lanes are on when $HIBRE_LCM_LANES is 1 (the
// supervisor's lockstep runs set it for their processes); off, everything is
// on the one URL, as every LCM tool expects (lcm-logplayer into a tracker).
// Pure: no LCM here, the Bus uses it.
#include <optional>
#include <string>
#include <vector>

namespace hibre::rt {

struct Lane {
  std::string url;                    // where its channels travel
  std::vector<std::string> channels;  // exact names
};

// The lanes of `url` (udpm only; none for memq://, file://...), whether
// lanes are on or not.
std::vector<Lane> lanes_of(const std::string& url);

// Whether $HIBRE_LCM_LANES asks for lanes.
bool lanes_enabled();

// The lane index (into lanes_of(url)) of an exact channel name, or nullopt
// for the main URL.
std::optional<size_t> lane_of_channel(const std::vector<Lane>& lanes, const std::string& channel);

// Which lanes an LCM subscription pattern (a regular expression, matched
// whole) may receive from: those with a channel it matches. The main URL is
// always subscribed.
std::vector<size_t> lanes_of_pattern(const std::vector<Lane>& lanes, const std::string& pattern);

}  // namespace hibre::rt
