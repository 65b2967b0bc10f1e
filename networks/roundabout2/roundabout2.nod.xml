<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by networks/author_sources.py; edit that file, not this one. -->
<nodes>
    <node id="r4" x="28.53" y="9.27" type="priority"/>
    <node id="r0" x="0.00" y="30.00" type="priority"/>
    <node id="r1" x="-28.53" y="9.27" type="priority"/>
    <node id="r2" x="-17.63" y="-24.27" type="priority"/>
    <node id="r3" x="17.63" y="-24.27" type="priority"/>
    <node id="o0" x="0.00" y="280.00" type="priority"/>
    <node id="o1" x="-266.30" y="86.52" type="priority"/>
    <node id="o2" x="-164.58" y="-226.52" type="priority"/>
    <node id="o3" x="164.58" y="-226.52" type="priority"/>
    <node id="o4" x="266.30" y="86.52" type="priority"/>
</nodes>
