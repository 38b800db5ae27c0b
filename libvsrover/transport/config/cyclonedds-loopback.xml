<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-2.0-or-later
     vsrover's built-in Cyclone DDS configuration: loopback only. Every vsrover program uses it
     when CYCLONEDDS_URI is unset (it is compiled in from this file). To connect a ROS 2 system
     (rmw_cyclonedds) or another DDS program to vsrover, give it the same configuration:
       export CYCLONEDDS_URI=file:///path/to/cyclonedds-loopback.xml
     (`vsr-dds config > cyclonedds-loopback.xml` writes this file.) -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
