<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by networks/author_sources.py; edit that file, not this one. -->
<types>
    <type id="town1" numLanes="1" speed="13.89" priority="2" width="3.30"/>
    <type id="town2" numLanes="2" speed="13.89" priority="3" width="3.30"/>
    <type id="ring1" numLanes="1" speed="8.33" priority="4" width="3.30"/>
    <type id="ring2" numLanes="2" speed="8.33" priority="4" width="3.30"/>
    <type id="slow1" numLanes="1" speed="8.33" priority="2" width="3.30"/>
</types>
