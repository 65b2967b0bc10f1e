<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by networks/author_sources.py; edit that file, not this one. -->
<nodes>
    <node id="g00" x="0.00" y="0.00" type="priority"/>
    <node id="g01" x="0.00" y="170.00" type="priority"/>
    <node id="g02" x="0.00" y="340.00" type="priority"/>
    <node id="g03" x="0.00" y="510.00" type="priority"/>
    <node id="g10" x="170.00" y="0.00" type="priority"/>
    <node id="g11" x="170.00" y="170.00" type="traffic_light"/>
    <node id="g12" x="170.00" y="340.00" type="traffic_light"/>
    <node id="g13" x="170.00" y="510.00" type="priority"/>
    <node id="g20" x="340.00" y="0.00" type="priority"/>
    <node id="g21" x="340.00" y="170.00" type="traffic_light"/>
    <node id="g22" x="340.00" y="340.00" type="traffic_light"/>
    <node id="g23" x="340.00" y="510.00" type="priority"/>
    <node id="g30" x="510.00" y="0.00" type="priority"/>
    <node id="g31" x="510.00" y="170.00" type="priority"/>
    <node id="g32" x="510.00" y="340.00" type="priority"/>
    <node id="g33" x="510.00" y="510.00" type="priority"/>
</nodes>
