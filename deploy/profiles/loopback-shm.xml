<?xml version="1.0" encoding="UTF-8"?>
<!--
  lamas loopback profile WITH shared memory (the default, loopback.xml, has
  none): every process on this host, nothing leaves loopback, no multicast.
  Faster (7-13% more lockstep steps per second here), but not safe
  against kill -9: a process killed inside a push into a peer's SHM port
  leaves that port's mutex locked and the peer deaf or crawling (Fast DDS
  2.9.1; loopback.xml says more). Use it for benchmarks and runs nothing
  kills; after a kill -9, `lamas shm-clean` removes the dead files.
  * Transports: SHM for user data between local processes, plus UDPv4 bound to
    127.0.0.1 (interfaceWhiteList) for discovery and as the fallback. The
    builtin transports are off, so nothing else is opened.
  * Discovery: unicast only. The custom metatraffic unicast locator replaces
    the multicast one; the initial peer 127.0.0.1 without a port expands to
    participant ids 0..maxInitialPeersRange-1 on this domain, so up to 32
    processes per host find each other (the Fast DDS default is 4).
  * Liveliness: a participant that dies is dropped after its 1 s lease
    (announced every 0.25 s, four chances); the default 20 s is too slow for
    recovery (issue 5: a dead process is noticed in about a second).
  Profile name: lamas_participant (common/dds/profile.hpp). Use it with
  LAMAS_DDS_PROFILE=/path/to/loopback-shm.xml or the services' dds-profile flag.
  * Socket buffers: 16 MiB asked for each UDP socket, as in loopback.xml
    (the kernel's net.core.rmem_max / wmem_max cap what it grants).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lamas_loopback_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>lamas_loopback_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>16777216</sendBufferSize>
        <receiveBufferSize>16777216</receiveBufferSize>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="lamas_participant">
      <rtps>
        <name>lamas</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>lamas_loopback_shm</transport_id>
          <transport_id>lamas_loopback_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>1</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
