<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by networks/author_sources.py; edit that file, not this one. -->
<edges>
    <edge id="r4_r0" from="r4" to="r0" type="ring2" spreadType="center" shape="28.53,9.27 27.66,11.63 26.59,13.90 25.33,16.07 23.90,18.14 22.29,20.07 20.54,21.87 18.63,23.51 16.60,24.99 14.45,26.29 12.20,27.41 9.87,28.33 7.46,29.06 5.00,29.58 2.51,29.89 0.00,30.00"/>
    <edge id="r0_r1" from="r0" to="r1" type="ring2" spreadType="center" shape="0.00,30.00 -2.51,29.89 -5.00,29.58 -7.46,29.06 -9.87,28.33 -12.20,27.41 -14.45,26.29 -16.60,24.99 -18.63,23.51 -20.54,21.87 -22.29,20.07 -23.90,18.14 -25.33,16.07 -26.59,13.90 -27.66,11.63 -28.53,9.27"/>
    <edge id="r1_r2" from="r1" to="r2" type="ring2" spreadType="center" shape="-28.53,9.27 -29.21,6.85 -29.68,4.38 -29.94,1.88 -29.99,-0.63 -29.84,-3.14 -29.47,-5.62 -28.89,-8.07 -28.12,-10.46 -27.14,-12.77 -25.98,-15.00 -24.63,-17.12 -23.12,-19.12 -21.43,-20.99 -19.60,-22.71 -17.63,-24.27"/>
    <edge id="r2_r3" from="r2" to="r3" type="ring2" spreadType="center" shape="-17.63,-24.27 -15.54,-25.66 -13.34,-26.87 -11.04,-27.89 -8.67,-28.72 -6.24,-29.34 -3.76,-29.76 -1.26,-29.97 1.26,-29.97 3.76,-29.76 6.24,-29.34 8.67,-28.72 11.04,-27.89 13.34,-26.87 15.54,-25.66 17.63,-24.27"/>
    <edge id="r3_r4" from="r3" to="r4" type="ring2" spreadType="center" shape="17.63,-24.27 19.60,-22.71 21.43,-20.99 23.12,-19.12 24.63,-17.12 25.98,-15.00 27.14,-12.77 28.12,-10.46 28.89,-8.07 29.47,-5.62 29.84,-3.14 29.99,-0.63 29.94,1.88 29.68,4.38 29.21,6.85 28.53,9.27"/>
    <edge id="o0_r0" from="o0" to="r0" type="town2"/>
    <edge id="r0_o0" from="r0" to="o0" type="town2"/>
    <edge id="o1_r1" from="o1" to="r1" type="town2"/>
    <edge id="r1_o1" from="r1" to="o1" type="town2"/>
    <edge id="o2_r2" from="o2" to="r2" type="town2"/>
    <edge id="r2_o2" from="r2" to="o2" type="town2"/>
    <edge id="o3_r3" from="o3" to="r3" type="town2"/>
    <edge id="r3_o3" from="r3" to="o3" type="town2"/>
    <edge id="o4_r4" from="o4" to="r4" type="town2"/>
    <edge id="r4_o4" from="r4" to="o4" type="town2"/>
    <edge id="o0_o1" from="o0" to="o1" type="town1"/>
    <edge id="o1_o0" from="o1" to="o0" type="town1"/>
    <edge id="o1_o2" from="o1" to="o2" type="town1"/>
    <edge id="o2_o1" from="o2" to="o1" type="town1"/>
    <edge id="o2_o3" from="o2" to="o3" type="town1"/>
    <edge id="o3_o2" from="o3" to="o2" type="town1"/>
    <edge id="o3_o4" from="o3" to="o4" type="town1"/>
    <edge id="o4_o3" from="o4" to="o3" type="town1"/>
    <edge id="o4_o0" from="o4" to="o0" type="town1"/>
    <edge id="o0_o4" from="o0" to="o4" type="town1"/>
    <roundabout nodes="r4 r0 r1 r2 r3" edges="r4_r0 r0_r1 r1_r2 r2_r3 r3_r4"/>
</edges>
