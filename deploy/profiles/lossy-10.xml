<?xml version="1.0" encoding="UTF-8"?>
<!--
  lamas loopback profile with 10% loss (issue 10, Build item 6): loopback.xml
  (UDPv4 on 127.0.0.1, unicast discovery, 1 s leases) where every process
  drops 10% of the DATA, HEARTBEAT and ACKNACK messages it sends (each at
  random), so reliable topics must repair by retransmission and best-effort
  heartbeats are lost outright. Discovery DATA (SPDP, SEDP) is never dropped; the
  builtin endpoints' heartbeats and acknacks are.
  Fast DDS 2.9.1's XML cannot name its test transport
  (test_UDPv4TransportDescriptor), so the participant property
  lamas.loss_percent asks for it: common/dds/lossy_transport.cpp swaps the
  UDPv4 transport below for a test transport with the same whitelist at
  participant creation, and writes the port-less initial peer out for
  participant ids 0..31 (the test transport ignores maxInitialPeersRange).
  Any percentage 0..100 works the same way in a copy of this file
  (scripts/loss_figures.sh makes such copies).
    lamas launch --dds-profile /usr/share/lamas/profiles/lossy-10.xml ...
  Profile name: lamas_participant (common/dds/profile.hpp).
  * Socket buffers: 16 MiB asked for each UDP socket, as in loopback.xml
    (the kernel's net.core.rmem_max / wmem_max cap what it grants).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lamas_lossy_udp</transport_id>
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
          <transport_id>lamas_lossy_udp</transport_id>
        </userTransports>
        <propertiesPolicy>
          <properties>
            <property>
              <name>lamas.loss_percent</name>
              <value>10</value>
            </property>
          </properties>
        </propertiesPolicy>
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
