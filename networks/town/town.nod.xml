<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by networks/author_sources.py; edit that file, not this one. -->
<nodes>
    <node id="raE" x="22.00" y="0.00" type="priority"/>
    <node id="raN" x="0.00" y="22.00" type="priority"/>
    <node id="raS" x="0.00" y="-22.00" type="priority"/>
    <node id="rbN" x="1200.00" y="25.00" type="priority"/>
    <node id="rbW" x="1175.00" y="0.00" type="priority"/>
    <node id="rbS" x="1200.00" y="-25.00" type="priority"/>
    <node id="t1" x="400.00" y="0.00" type="traffic_light"/>
    <node id="t2" x="800.00" y="0.00" type="traffic_light"/>
    <node id="p1" x="400.00" y="400.00" type="priority"/>
    <node id="p2" x="800.00" y="400.00" type="priority"/>
    <node id="s2" x="400.00" y="-300.00" type="priority"/>
    <node id="s3" x="800.00" y="-300.00" type="priority"/>
    <node id="cNW" x="0.00" y="400.00" type="priority"/>
    <node id="cNE" x="1200.00" y="400.00" type="priority"/>
    <node id="cSW" x="0.00" y="-300.00" type="priority"/>
    <node id="h" x="1200.00" y="-200.00" type="priority"/>
</nodes>
