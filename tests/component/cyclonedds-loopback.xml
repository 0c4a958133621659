<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for the component/e2e tests (set through CYCLONEDDS_URI by ctest).
  Pins the loopback interface and uses unicast discovery to 127.0.0.1, so that the tests work
  on a machine without multicast, without a usable ethernet interface, or with one that other
  hosts share, and never send DDS traffic off the host. Each test uses its own domain id.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
