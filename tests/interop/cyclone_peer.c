/* cyclone_peer: an Eclipse Cyclone DDS participant on a lamas run's domain
 * (issue 10, Build item 7). Its types come from idl/lamas_wire.idl through
 * Cyclone's idlc at build time (tests/interop/CMakeLists.txt), never from the
 * Fast DDS side: the IDL is the contract. Configure Cyclone with CYCLONEDDS_URI
 * (deploy/interop/cyclonedds-loopback.xml joins the loopback profile).
 *
 *   cyclone_peer watch  DOMAIN TIMEOUT_S EPISODES
 *       reads all ten lamas topics, checks every sample, and ends once it has
 *       EPISODES EpisodeReports (durable: all of them, whenever it joined),
 *       and every step from the first it saw on each stream up to the last
 *       (the EpisodeReports' steps add up to the run's), every topic seen at
 *       least once. A volatile stream (Tick, Transition, AgentAction) is seen
 *       from the moment that writer matched this reader: DDS keeps no history
 *       for late readers there. Steps are counted once each: the referee
 *       re-announces a stalled step's Tick and Transition. A Tick is seen on
 *       its own topic or inside the Transition of the step before it.
 *   cyclone_peer inject DOMAIN TIMEOUT_S BATCHES
 *       waits for the run's GameSpec and the store's reinforcement reader, then
 *       writes BATCHES ReinforcementBatches with a wrong run id, and ends once
 *       the store's StoreStats count them as wrong-run rejections.
 *
 * Prints "ready" once its readers exist, then one line "result {...}" (flat
 * JSON). Exit code: 0 all checks passed, 1 a check failed, 2 usage or DDS
 * error, 3 timed out.
 *
 * Only members present in every protocol-3 layout are read (run ids, hashes,
 * sizes, sequences), and protocol 6's Transition.next_tick; StoreStats'
 * rejections are its name/value counters other than duplicates and conflicts
 * (common/protocol/store_core.cpp). */
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "lamas_wire.h"

enum Topic {
  kGameSpec, kTick, kAction, kTransition, kReinforcement, kShard, kStoreStats, kHeartbeat, kAssignment,
  kEpisodeReport, kTopics
};

/* Names and QoS as common/dds/topics.hpp and common/dds/qos.cpp define them. */
static const struct {
  const char* name;
  const dds_topic_descriptor_t* type;
  int durable;   /* TRANSIENT_LOCAL on the Fast DDS writer */
  int reliable;  /* RELIABLE on the Fast DDS writer */
} kTopicTable[kTopics] = {
    {"lamas/game_spec", &lamas_wire_GameSpec_desc, 1, 1},
    {"lamas/tick", &lamas_wire_Tick_desc, 0, 1},
    {"lamas/action", &lamas_wire_AgentAction_desc, 0, 1},
    {"lamas/transition", &lamas_wire_Transition_desc, 0, 1},
    {"lamas/reinforcement", &lamas_wire_ReinforcementBatch_desc, 0, 1},
    {"lamas/automaton_shard", &lamas_wire_AutomatonShard_desc, 1, 1},
    {"lamas/store_stats", &lamas_wire_StoreStats_desc, 1, 1},
    {"lamas/walker_heartbeat", &lamas_wire_WalkerHeartbeat_desc, 0, 0},
    {"lamas/walker_assignment", &lamas_wire_WalkerAssignment_desc, 1, 1},
    {"lamas/episode_report", &lamas_wire_EpisodeReport_desc, 1, 1},
};

/* Which indices (steps, episodes) were seen: a growable bitmap. */
typedef struct {
  unsigned char* bits;
  size_t size;
  long long distinct;
  uint64_t first;  /* the lowest index seen; UINT64_MAX before any */
} Seen;

static void SeeIndex(Seen* seen, uint64_t index) {
  if (index >= (uint64_t)1 << 32) return;  /* not a plausible step */
  if (seen->distinct == 0 || index < seen->first) seen->first = index;
  if (index / 8 >= seen->size) {
    const size_t size = (size_t)(index / 8 + 1) * 2;
    seen->bits = realloc(seen->bits, size);
    if (seen->bits == NULL) abort();
    memset(seen->bits + seen->size, 0, size - seen->size);
    seen->size = size;
  }
  const unsigned char bit = (unsigned char)(1u << (index % 8));
  if (!(seen->bits[index / 8] & bit)) {
    seen->bits[index / 8] |= bit;
    ++seen->distinct;
  }
}

static struct {
  long long count[kTopics];  /* samples, re-announcements included */
  Seen tick_steps, transition_steps, action_steps[8], episodes;
  uint64_t run_id;          /* from GameSpec; 0 before it */
  char game_hash[65];
  uint32_t num_agents;
  uint32_t total_automata;
  uint64_t foreign_run_ids; /* samples whose run id is not the GameSpec's */
  uint64_t pending_run_ids[64];
  int pending;              /* run ids seen before the GameSpec */
  long long report_steps;   /* sum of EpisodeReport.steps */
  long long shard_automata; /* automata checked in shards */
  uint64_t wrong_run;       /* the store's wrong-run counter, latest */
  uint64_t stats_rejected;  /* the store's rejections of every kind, latest */
  int errors;
  char first_error[256];
} g;

static void Fail(const char* format, ...) {
  if (g.errors++ == 0) {
    va_list args;
    va_start(args, format);
    vsnprintf(g.first_error, sizeof g.first_error, format, args);
    va_end(args);
  }
}

static void SeeRunId(enum Topic topic, uint64_t run_id) {
  if (g.run_id == 0) {
    if (g.pending < 64) g.pending_run_ids[g.pending++] = run_id;
    return;
  }
  if (run_id != g.run_id) {
    ++g.foreign_run_ids;
    Fail("%s: run id %" PRIu64 " is not the GameSpec's %" PRIu64, kTopicTable[topic].name, run_id, g.run_id);
  }
}

static int IsHex64(const char* s) {
  if (strlen(s) != 64) return 0;
  for (; *s; ++s) {
    if (!((*s >= '0' && *s <= '9') || (*s >= 'a' && *s <= 'f'))) return 0;
  }
  return 1;
}

static void OnGameSpec(const lamas_wire_GameSpec* s) {
  if (s->protocol_version != lamas_wire_WIRE_PROTOCOL_VERSION) {
    Fail("GameSpec: protocol %" PRIu32 ", this peer speaks %d", s->protocol_version,
         lamas_wire_WIRE_PROTOCOL_VERSION);
  }
  if (s->run_id == 0) Fail("GameSpec: run id 0");
  if (!IsHex64(s->game_hash)) Fail("GameSpec: game_hash '%s' is not 64 hex digits", s->game_hash);
  if (s->num_agents < 1 || s->num_agents > 8) Fail("GameSpec: %" PRIu32 " agents", s->num_agents);
  if (s->game_definition._length == 0) Fail("GameSpec: empty game_definition");
  if (s->total_automata == 0 || s->shard_size == 0) Fail("GameSpec: empty table layout");
  if (g.run_id != 0 && g.run_id != s->run_id) Fail("GameSpec: a second run id");
  g.run_id = s->run_id;
  memcpy(g.game_hash, s->game_hash, sizeof g.game_hash);
  g.num_agents = s->num_agents;
  g.total_automata = s->total_automata;
  for (int i = 0; i < g.pending; ++i) SeeRunId(kGameSpec, g.pending_run_ids[i]);
  g.pending = 0;
}

static void OnSample(enum Topic topic, const void* sample) {
  ++g.count[topic];
  switch (topic) {
    case kGameSpec:
      OnGameSpec(sample);
      break;
    case kTick: {
      const lamas_wire_Tick* s = sample;
      SeeRunId(topic, s->run_id);
      if (s->old_state < 0) Fail("Tick %" PRIu64 ": state %" PRId32, s->step, s->old_state);
      SeeIndex(&g.tick_steps, s->step);
      break;
    }
    case kAction: {
      const lamas_wire_AgentAction* s = sample;
      SeeRunId(topic, s->run_id);
      if (s->agent >= 8) {
        Fail("AgentAction: agent %" PRIu32, s->agent);
        break;
      }
      if (g.num_agents && s->agent >= g.num_agents) Fail("AgentAction: agent %" PRIu32, s->agent);
      SeeIndex(&g.action_steps[s->agent], s->step);
      break;
    }
    case kTransition: {
      const lamas_wire_Transition* s = sample;
      SeeRunId(topic, s->run_id);
      if (g.num_agents && (s->joint_action._length != g.num_agents || s->rewards._length != g.num_agents)) {
        Fail("Transition %" PRIu64 ": %" PRIu32 " actions, %" PRIu32 " rewards", s->step, s->joint_action._length,
             s->rewards._length);
      }
      SeeIndex(&g.transition_steps, s->step);
      /* Protocol 6: the next step's Tick may ride in the Transition. */
      if (s->next_tick._length > 1)
        Fail("Transition %" PRIu64 ": %" PRIu32 " next ticks", s->step, s->next_tick._length);
      if (s->next_tick._length == 1) {
        const lamas_wire_Tick* t = &s->next_tick._buffer[0];
        SeeRunId(kTick, t->run_id);
        if (t->step != s->step + 1)
          Fail("Transition %" PRIu64 ": carries Tick %" PRIu64, s->step, t->step);
        if (t->episode == s->episode && t->old_state != s->new_state) {
          Fail("Transition %" PRIu64 ": ends in %" PRId32 ", its Tick starts in %" PRId32, s->step,
               s->new_state, t->old_state);
        }
        SeeIndex(&g.tick_steps, t->step);
      }
      break;
    }
    case kReinforcement: {
      const lamas_wire_ReinforcementBatch* s = sample;
      SeeRunId(topic, s->run_id);
      if (g.run_id && strcmp(s->game_hash, g.game_hash) != 0) Fail("ReinforcementBatch: another game");
      if (s->source[0] == '\0') Fail("ReinforcementBatch: no source");
      for (uint32_t i = 0; i < s->reinforcements._length; ++i) {
        const lamas_wire_Reinforcement* r = &s->reinforcements._buffer[i];
        if (!(r->beta >= 0.0 && r->beta <= 1.0)) Fail("ReinforcementBatch %s: beta %g", s->source, r->beta);
        if (g.total_automata && r->automaton >= g.total_automata) Fail("ReinforcementBatch: automaton");
      }
      break;
    }
    case kShard: {
      const lamas_wire_AutomatonShard* s = sample;
      SeeRunId(topic, s->run_id);
      if (s->num_actions._length != s->count) Fail("AutomatonShard %" PRIu32 ": count", s->shard);
      uint32_t offset = 0;
      for (uint32_t k = 0; k < s->num_actions._length && offset <= s->probabilities._length; ++k) {
        const uint32_t r = s->num_actions._buffer[k];
        if (offset + r > s->probabilities._length) break;
        double sum = 0.0;
        for (uint32_t j = 0; j < r; ++j) {
          const double p = s->probabilities._buffer[offset + j];
          if (!(p >= 0.0 && p <= 1.0)) Fail("AutomatonShard %" PRIu32 ": probability %g", s->shard, p);
          sum += p;
        }
        if (fabs(sum - 1.0) > 1e-9) {
          Fail("AutomatonShard %" PRIu32 ": automaton %" PRIu32 " sums to %.17g", s->shard, s->first_automaton + k,
               sum);
        }
        offset += r;
        ++g.shard_automata;
      }
      if (offset != s->probabilities._length) Fail("AutomatonShard %" PRIu32 ": layout", s->shard);
      break;
    }
    case kStoreStats: {
      const lamas_wire_StoreStats* s = sample;
      SeeRunId(topic, s->run_id);
      if (s->applied > 0 && s->batches == 0) Fail("StoreStats: applied without batches");
      uint64_t rejected = 0;
      for (uint32_t i = 0; i < s->counters._length; ++i) {
        const char* name = s->counters._buffer[i].name;
        if (strcmp(name, "wrong_run") == 0) g.wrong_run = s->counters._buffer[i].value;
        if (strcmp(name, "duplicates") != 0 && strcmp(name, "conflicts") != 0) rejected += s->counters._buffer[i].value;
      }
      g.stats_rejected = rejected;
      break;
    }
    case kHeartbeat: {
      const lamas_wire_WalkerHeartbeat* s = sample;
      SeeRunId(topic, s->run_id);
      if (s->walker[0] == '\0') Fail("WalkerHeartbeat: no walker name");
      break;
    }
    case kAssignment: {
      const lamas_wire_WalkerAssignment* s = sample;
      SeeRunId(topic, s->run_id);
      for (uint32_t i = 0; i < s->dummy_states._length; ++i) {
        if (s->dummy_states._buffer[i] < 0) Fail("WalkerAssignment %s: state %" PRId32, s->walker,
                                                 s->dummy_states._buffer[i]);
      }
      break;
    }
    case kEpisodeReport: {
      const lamas_wire_EpisodeReport* s = sample;
      SeeRunId(topic, s->run_id);
      if (g.num_agents && s->rewards._length != g.num_agents) Fail("EpisodeReport %" PRIu32 ": rewards", s->episode);
      if (!(s->start_entropy >= 0.0) || !(s->general_entropy >= 0.0)) Fail("EpisodeReport: entropy");
      const long long before = g.episodes.distinct;
      SeeIndex(&g.episodes, s->episode);
      if (g.episodes.distinct > before) g.report_steps += s->steps;
      break;
    }
    case kTopics:
      break;
  }
}

static dds_qos_t* ReaderQos(int topic) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, kTopicTable[topic].reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_SECS(1));
  dds_qset_durability(qos, kTopicTable[topic].durable ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_ignorelocal(qos, DDS_IGNORELOCAL_PARTICIPANT);  /* not our own intruding batches */
  return qos;
}

static long long MissedActions(void);

static void PrintResult(int timed_out) {
  printf("result {\"run_id\":\"%" PRIu64 "\"", g.run_id);
  for (int t = 0; t < kTopics; ++t) {
    const char* slash = strchr(kTopicTable[t].name, '/');
    printf(",\"%s\":%lld", slash + 1, g.count[t]);
  }
  long long actions = 0;
  for (int a = 0; a < 8; ++a) actions += g.action_steps[a].distinct;
  printf(",\"distinct_ticks\":%lld,\"first_tick\":%" PRIu64 ",\"distinct_transitions\":%lld,\"first_transition\":%" PRIu64
         ",\"distinct_actions\":%lld,\"missed_actions\":%lld,\"episodes\":%lld",
         g.tick_steps.distinct, g.tick_steps.first, g.transition_steps.distinct, g.transition_steps.first, actions,
         MissedActions(), g.episodes.distinct);
  printf(",\"report_steps\":%lld,\"shard_automata\":%lld,\"foreign_run_ids\":%" PRIu64
         ",\"store_wrong_run\":%" PRIu64 ",\"store_rejected\":%" PRIu64
         ",\"timed_out\":%s,\"errors\":%d,\"first_error\":\"%s\"}\n",
         g.report_steps, g.shard_automata, g.foreign_run_ids, g.wrong_run, g.stats_rejected,
         timed_out ? "true" : "false", g.errors, g.first_error);
  fflush(stdout);
}

/* Steps [first seen, last step of the run] missing from `seen`. */
static long long Missed(const Seen* seen) {
  if (seen->distinct == 0) return g.report_steps;
  return g.report_steps - (long long)seen->first - seen->distinct;
}

static long long MissedActions(void) {
  long long missed = 0;
  for (uint32_t a = 0; a < g.num_agents && a < 8; ++a) missed += Missed(&g.action_steps[a]);
  return missed;
}

static int WatchDone(long episodes) {
  for (int t = 0; t < kTopics; ++t) {
    if (g.count[t] == 0) return 0;
  }
  return g.episodes.distinct == episodes && Missed(&g.tick_steps) == 0 && Missed(&g.transition_steps) == 0 &&
         MissedActions() == 0;
}

static int Usage(void) {
  fprintf(stderr, "usage: cyclone_peer watch DOMAIN TIMEOUT_S EPISODES | inject DOMAIN TIMEOUT_S BATCHES\n");
  return 2;
}

static int Check(dds_return_t rc, const char* what) {
  if (rc < 0) {
    fprintf(stderr, "cyclone_peer: %s: %s\n", what, dds_strretcode(rc));
    exit(2);
  }
  return rc;
}

int main(int argc, char** argv) {
  if (argc != 5) return Usage();
  const int inject = strcmp(argv[1], "inject") == 0;
  if (!inject && strcmp(argv[1], "watch") != 0) return Usage();
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[2]);
  const dds_time_t deadline = dds_time() + DDS_SECS(atoi(argv[3]));
  const long batches = inject ? atol(argv[4]) : 0;
  const long episodes = inject ? 0 : atol(argv[4]);

  const dds_entity_t participant = Check(dds_create_participant(domain, NULL, NULL), "participant");
  const dds_entity_t waitset = Check(dds_create_waitset(participant), "waitset");
  /* The run's DDS partition (common/net/run_directory.hpp): `lamas launch --run interop`. */
  dds_qos_t* in_run = dds_create_qos();
  dds_qset_partition1(in_run, "lamas.interop");
  const dds_entity_t subscriber = Check(dds_create_subscriber(participant, in_run, NULL), "subscriber");
  const dds_entity_t publisher = Check(dds_create_publisher(participant, in_run, NULL), "publisher");
  dds_delete_qos(in_run);
  dds_entity_t topics[kTopics];
  dds_entity_t readers[kTopics];
  for (int t = 0; t < kTopics; ++t) {
    topics[t] = Check(dds_create_topic(participant, kTopicTable[t].type, kTopicTable[t].name, NULL, NULL), "topic");
    dds_qos_t* qos = ReaderQos(t);
    readers[t] = Check(dds_create_reader(subscriber, topics[t], qos, NULL), "reader");
    dds_delete_qos(qos);
    Check(dds_set_status_mask(readers[t], DDS_DATA_AVAILABLE_STATUS), "status mask");
    Check(dds_waitset_attach(waitset, readers[t], t), "attach");
  }
  dds_entity_t writer = 0;
  if (inject) {
    /* The store's reader: RELIABLE, VOLATILE, KEEP_ALL (qos.cpp kReinforcement). */
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    writer = Check(dds_create_writer(publisher, topics[kReinforcement], qos, NULL), "writer");
    dds_delete_qos(qos);
  }
  printf("ready\n");
  fflush(stdout);

  long written = 0;
  int done = 0;
  while (!done && dds_time() < deadline) {
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(100));
    for (int t = 0; t < kTopics; ++t) {
      void* samples[64] = {NULL};
      dds_sample_info_t infos[64];
      dds_return_t n;
      while ((n = dds_take(readers[t], samples, infos, 64, 64)) > 0) {
        for (int i = 0; i < n; ++i) {
          if (infos[i].valid_data) OnSample(t, samples[i]);
        }
        dds_return_loan(readers[t], samples, n);
      }
    }
    if (!inject) {
      done = WatchDone(episodes);
      continue;
    }
    if (written == 0 && g.run_id != 0) {
      dds_publication_matched_status_t matched;
      Check(dds_get_publication_matched_status(writer, &matched), "matched");
      if (matched.current_count == 0) continue;  /* the store's reader not yet */
      lamas_wire_Reinforcement update = {.automaton = 0, .action = 0, .beta = 0.5};
      lamas_wire_ReinforcementBatch batch;
      memset(&batch, 0, sizeof batch);
      snprintf(batch.source, sizeof batch.source, "cyclone-intruder");
      batch.role = lamas_wire_SOURCE_ROLE_WALKER;
      batch.incarnation = 1;
      batch.run_id = g.run_id ^ 0x5a5a5a5a5a5a5a5aULL;  /* any other run */
      memcpy(batch.game_hash, g.game_hash, sizeof batch.game_hash);
      batch.reinforcements._length = batch.reinforcements._maximum = 1;
      batch.reinforcements._buffer = &update;
      for (; written < batches; ++written) {
        batch.batch = (uint64_t)written;
        Check(dds_write(writer, &batch), "write");
      }
    }
    done = written == batches && g.wrong_run >= (uint64_t)batches;
  }
  PrintResult(!done);
  dds_delete(participant);
  if (!done) return 3;
  return g.errors == 0 ? 0 : 1;
}
