<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS XML profile for a ROS 2 node (rmw_fastrtps_cpp) that joins a road test
  as the vessel under test, for the session "my-session" on the same host as
  `roadtest run`. Point FASTRTPS_DEFAULT_PROFILES_FILE (Humble, Iron, Jazzy;
  FASTDDS_DEFAULT_PROFILES_FILE from Fast DDS 3 / Kilted on) at this file and
  set ROS_DOMAIN_ID to the road test's domain (ROADTEST_DOMAIN). docs/dds.md,
  "ROS 2 interop", explains every element; ros2/interop/ros2-node-env writes a
  copy for the session `roadtest run` hands over.

  Required for every node: the partition (both profiles below). Every roadtest
  endpoint lives in the partition "roadtest/<session id>"; ROS 2 has no
  partition QoS, so a node gets it from its default publisher and subscriber
  profiles, which rmw_fastrtps uses for the one Publisher and one Subscriber of
  its participant. That moves every topic of the node into the partition.
  Replace my-session by the session id.

  Single host only: the participant profile. `roadtest run` starts the proctor
  and the evaluator on 127.0.0.1 only, with unicast discovery and no shared
  memory (idl/topics.h, LoopbackParticipantQos); this profile gives the node the
  same transport. On a real network (proctor started with network "default"),
  drop the participant profile.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>roadtest_loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- initial peers are tried at the ports of participant ids 0..31 -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="roadtest_vessel_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>roadtest_loopback_udp</transport_id>
        </userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <publisher profile_name="roadtest_session_publisher" is_default_profile="true">
      <qos>
        <partition>
          <names>
            <name>roadtest/my-session</name>
          </names>
        </partition>
      </qos>
    </publisher>

    <subscriber profile_name="roadtest_session_subscriber" is_default_profile="true">
      <qos>
        <partition>
          <names>
            <name>roadtest/my-session</name>
          </names>
        </partition>
      </qos>
    </subscriber>
  </profiles>
</dds>
