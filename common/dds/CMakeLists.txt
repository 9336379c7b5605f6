# The thin DDS layer: RAII entities, topic names, the QoS table, profiles.
# No engine logic here.
lamas_add_library(NAME dds
  SRCS dds_error.cpp fresh_identity.cpp participant.cpp profile.cpp qos.cpp reader.cpp writer.cpp waitset_loop.cpp
       signal_stop.cpp zombie_shm.cpp lossy_transport.cpp participant_census.cpp socket_buffers.cpp batch_type.cpp
  DEPS lamas::idl lamas::core fastrtps)
