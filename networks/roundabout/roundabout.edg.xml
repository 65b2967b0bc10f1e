<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by networks/author_sources.py; edit that file, not this one. -->
<edges>
    <edge id="rE_rN" from="rE" to="rN" type="ring1" spreadType="center" shape="22.00,0.00 21.92,1.92 21.67,3.82 21.25,5.69 20.67,7.52 19.94,9.30 19.05,11.00 18.02,12.62 16.85,14.14 15.56,15.56 14.14,16.85 12.62,18.02 11.00,19.05 9.30,19.94 7.52,20.67 5.69,21.25 3.82,21.67 1.92,21.92 0.00,22.00"/>
    <edge id="rN_rW" from="rN" to="rW" type="ring1" spreadType="center" shape="0.00,22.00 -1.92,21.92 -3.82,21.67 -5.69,21.25 -7.52,20.67 -9.30,19.94 -11.00,19.05 -12.62,18.02 -14.14,16.85 -15.56,15.56 -16.85,14.14 -18.02,12.62 -19.05,11.00 -19.94,9.30 -20.67,7.52 -21.25,5.69 -21.67,3.82 -21.92,1.92 -22.00,0.00"/>
    <edge id="rW_rS" from="rW" to="rS" type="ring1" spreadType="center" shape="-22.00,0.00 -21.92,-1.92 -21.67,-3.82 -21.25,-5.69 -20.67,-7.52 -19.94,-9.30 -19.05,-11.00 -18.02,-12.62 -16.85,-14.14 -15.56,-15.56 -14.14,-16.85 -12.62,-18.02 -11.00,-19.05 -9.30,-19.94 -7.52,-20.67 -5.69,-21.25 -3.82,-21.67 -1.92,-21.92 0.00,-22.00"/>
    <edge id="rS_rE" from="rS" to="rE" type="ring1" spreadType="center" shape="0.00,-22.00 1.92,-21.92 3.82,-21.67 5.69,-21.25 7.52,-20.67 9.30,-19.94 11.00,-19.05 12.62,-18.02 14.14,-16.85 15.56,-15.56 16.85,-14.14 18.02,-12.62 19.05,-11.00 19.94,-9.30 20.67,-7.52 21.25,-5.69 21.67,-3.82 21.92,-1.92 22.00,0.00"/>
    <edge id="oE_rE" from="oE" to="rE" type="town1"/>
    <edge id="rE_oE" from="rE" to="oE" type="town1"/>
    <edge id="oN_rN" from="oN" to="rN" type="town1"/>
    <edge id="rN_oN" from="rN" to="oN" type="town1"/>
    <edge id="oW_rW" from="oW" to="rW" type="town1"/>
    <edge id="rW_oW" from="rW" to="oW" type="town1"/>
    <edge id="oS_rS" from="oS" to="rS" type="town1"/>
    <edge id="rS_oS" from="rS" to="oS" type="town1"/>
    <edge id="oE_cNE" from="oE" to="cNE" type="town1"/>
    <edge id="cNE_oE" from="cNE" to="oE" type="town1"/>
    <edge id="cNE_oN" from="cNE" to="oN" type="town1"/>
    <edge id="oN_cNE" from="oN" to="cNE" type="town1"/>
    <edge id="oN_cNW" from="oN" to="cNW" type="town1"/>
    <edge id="cNW_oN" from="cNW" to="oN" type="town1"/>
    <edge id="cNW_oW" from="cNW" to="oW" type="town1"/>
    <edge id="oW_cNW" from="oW" to="cNW" type="town1"/>
    <edge id="oW_cSW" from="oW" to="cSW" type="town1"/>
    <edge id="cSW_oW" from="cSW" to="oW" type="town1"/>
    <edge id="cSW_oS" from="cSW" to="oS" type="town1"/>
    <edge id="oS_cSW" from="oS" to="cSW" type="town1"/>
    <edge id="oS_cSE" from="oS" to="cSE" type="town1"/>
    <edge id="cSE_oS" from="cSE" to="oS" type="town1"/>
    <edge id="cSE_oE" from="cSE" to="oE" type="town1"/>
    <edge id="oE_cSE" from="oE" to="cSE" type="town1"/>
    <roundabout nodes="rE rN rW rS" edges="rE_rN rN_rW rW_rS rS_rE"/>
</edges>
