<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by networks/author_sources.py; edit that file, not this one. -->
<nodes>
    <node id="rE" x="22.00" y="0.00" type="priority"/>
    <node id="rN" x="0.00" y="22.00" type="priority"/>
    <node id="rW" x="-22.00" y="0.00" type="priority"/>
    <node id="rS" x="0.00" y="-22.00" type="priority"/>
    <node id="oE" x="250.00" y="0.00" type="priority"/>
    <node id="oN" x="0.00" y="250.00" type="priority"/>
    <node id="oW" x="-250.00" y="0.00" type="priority"/>
    <node id="oS" x="0.00" y="-250.00" type="priority"/>
    <node id="cNE" x="250.00" y="250.00" type="priority"/>
    <node id="cNW" x="-250.00" y="250.00" type="priority"/>
    <node id="cSW" x="-250.00" y="-250.00" type="priority"/>
    <node id="cSE" x="250.00" y="-250.00" type="priority"/>
</nodes>
