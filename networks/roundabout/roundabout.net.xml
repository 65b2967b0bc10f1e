<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by networks/build.py with Eclipse SUMO netconvert 1.28.0
     inputs: roundabout.nod.xml roundabout.edg.xml ../common.typ.xml
     options: no-internal-links=false roundabouts.guess=false no-turnarounds=true junctions.corner-detail=5 tls.default-type=static lefthand=false precision=2 -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="250.00,250.00" convBoundary="0.00,0.00,500.00,500.00" origBoundary="-250.00,-250.00,250.00,250.00" projParameter="!"/>

    <type id="ring1" priority="4" numLanes="1" speed="8.33" width="3.30"/>
    <type id="town1" priority="2" numLanes="1" speed="13.89" width="3.30"/>

    <edge id=":cNE_0" function="internal">
        <lane id=":cNE_0_0" index="0" speed="6.17" length="7.98" width="3.30" shape="501.65,496.70 501.34,498.87 500.41,500.41 498.87,501.34 496.70,501.65"/>
    </edge>
    <edge id=":cNE_1" function="internal">
        <lane id=":cNE_1_0" index="0" speed="3.96" length="2.66" width="3.30" shape="496.70,498.35 497.42,498.25 497.94,497.94 498.25,497.42 498.35,496.70"/>
    </edge>
    <edge id=":cNW_0" function="internal">
        <lane id=":cNW_0_0" index="0" speed="6.17" length="7.98" width="3.30" shape="3.30,501.65 1.13,501.34 -0.41,500.41 -1.34,498.87 -1.65,496.70"/>
    </edge>
    <edge id=":cNW_1" function="internal">
        <lane id=":cNW_1_0" index="0" speed="3.96" length="2.66" width="3.30" shape="1.65,496.70 1.75,497.42 2.06,497.94 2.58,498.25 3.30,498.35"/>
    </edge>
    <edge id=":cSE_0" function="internal">
        <lane id=":cSE_0_0" index="0" speed="3.96" length="2.66" width="3.30" shape="498.35,3.30 498.25,2.58 497.94,2.06 497.42,1.75 496.70,1.65"/>
    </edge>
    <edge id=":cSE_1" function="internal">
        <lane id=":cSE_1_0" index="0" speed="6.17" length="7.98" width="3.30" shape="496.70,-1.65 498.87,-1.34 500.41,-0.41 501.34,1.13 501.65,3.30"/>
    </edge>
    <edge id=":cSW_0" function="internal">
        <lane id=":cSW_0_0" index="0" speed="6.17" length="7.98" width="3.30" shape="-1.65,3.30 -1.34,1.13 -0.41,-0.41 1.13,-1.34 3.30,-1.65"/>
    </edge>
    <edge id=":cSW_1" function="internal">
        <lane id=":cSW_1_0" index="0" speed="3.96" length="2.66" width="3.30" shape="3.30,1.65 2.58,1.75 2.06,2.06 1.75,2.58 1.65,3.30"/>
    </edge>
    <edge id=":oE_0" function="internal">
        <lane id=":oE_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="498.35,257.30 498.00,254.83 496.94,253.06 495.17,252.00 492.70,251.65"/>
    </edge>
    <edge id=":oE_1" function="internal">
        <lane id=":oE_1_0" index="0" speed="13.89" length="14.60" width="3.30" shape="498.35,257.30 498.35,242.70"/>
    </edge>
    <edge id=":oE_2" function="internal">
        <lane id=":oE_2_0" index="0" speed="13.89" length="14.60" width="3.30" shape="501.65,242.70 501.65,257.30"/>
    </edge>
    <edge id=":oE_3" function="internal">
        <lane id=":oE_3_0" index="0" speed="8.07" length="4.21" width="3.30" shape="501.65,242.70 501.09,246.62 500.96,246.84"/>
    </edge>
    <edge id=":oE_6" function="internal">
        <lane id=":oE_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="500.96,246.84 499.41,249.41 496.62,251.09 492.70,251.65"/>
    </edge>
    <edge id=":oE_4" function="internal">
        <lane id=":oE_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="492.70,248.35 495.17,248.00 496.94,246.94 498.00,245.17 498.35,242.70"/>
    </edge>
    <edge id=":oE_5" function="internal">
        <lane id=":oE_5_0" index="0" speed="8.07" length="14.43" width="3.30" shape="492.70,248.35 496.62,248.91 499.41,250.59 501.09,253.38 501.65,257.30"/>
    </edge>
    <edge id=":oN_0" function="internal">
        <lane id=":oN_0_0" index="0" speed="13.89" length="14.60" width="3.30" shape="257.30,501.65 242.70,501.65"/>
    </edge>
    <edge id=":oN_1" function="internal">
        <lane id=":oN_1_0" index="0" speed="8.07" length="4.21" width="3.30" shape="257.30,501.65 253.38,501.09 253.16,500.96"/>
    </edge>
    <edge id=":oN_6" function="internal">
        <lane id=":oN_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="253.16,500.96 250.59,499.41 248.91,496.62 248.35,492.70"/>
    </edge>
    <edge id=":oN_2" function="internal">
        <lane id=":oN_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="251.65,492.70 252.00,495.17 253.06,496.94 254.83,498.00 257.30,498.35"/>
    </edge>
    <edge id=":oN_3" function="internal">
        <lane id=":oN_3_0" index="0" speed="8.07" length="14.43" width="3.30" shape="251.65,492.70 251.09,496.62 249.41,499.41 246.62,501.09 242.70,501.65"/>
    </edge>
    <edge id=":oN_4" function="internal">
        <lane id=":oN_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="242.70,498.35 245.17,498.00 246.94,496.94 248.00,495.17 248.35,492.70"/>
    </edge>
    <edge id=":oN_5" function="internal">
        <lane id=":oN_5_0" index="0" speed="13.89" length="14.60" width="3.30" shape="242.70,498.35 257.30,498.35"/>
    </edge>
    <edge id=":oS_0" function="internal">
        <lane id=":oS_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="248.35,7.30 248.00,4.83 246.94,3.06 245.17,2.00 242.70,1.65"/>
    </edge>
    <edge id=":oS_1" function="internal">
        <lane id=":oS_1_0" index="0" speed="8.07" length="14.43" width="3.30" shape="248.35,7.30 248.91,3.38 250.59,0.59 253.38,-1.09 257.30,-1.65"/>
    </edge>
    <edge id=":oS_2" function="internal">
        <lane id=":oS_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="257.30,1.65 254.83,2.00 253.06,3.06 252.00,4.83 251.65,7.30"/>
    </edge>
    <edge id=":oS_3" function="internal">
        <lane id=":oS_3_0" index="0" speed="13.89" length="14.60" width="3.30" shape="257.30,1.65 242.70,1.65"/>
    </edge>
    <edge id=":oS_4" function="internal">
        <lane id=":oS_4_0" index="0" speed="13.89" length="14.60" width="3.30" shape="242.70,-1.65 257.30,-1.65"/>
    </edge>
    <edge id=":oS_5" function="internal">
        <lane id=":oS_5_0" index="0" speed="8.07" length="4.21" width="3.30" shape="242.70,-1.65 246.62,-1.09 246.84,-0.96"/>
    </edge>
    <edge id=":oS_6" function="internal">
        <lane id=":oS_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="246.84,-0.96 249.41,0.59 251.09,3.38 251.65,7.30"/>
    </edge>
    <edge id=":oW_0" function="internal">
        <lane id=":oW_0_0" index="0" speed="13.89" length="14.60" width="3.30" shape="-1.65,257.30 -1.65,242.70"/>
    </edge>
    <edge id=":oW_1" function="internal">
        <lane id=":oW_1_0" index="0" speed="8.07" length="4.21" width="3.30" shape="-1.65,257.30 -1.09,253.38 -0.96,253.16"/>
    </edge>
    <edge id=":oW_6" function="internal">
        <lane id=":oW_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="-0.96,253.16 0.59,250.59 3.38,248.91 7.30,248.35"/>
    </edge>
    <edge id=":oW_2" function="internal">
        <lane id=":oW_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="7.30,251.65 4.83,252.00 3.06,253.06 2.00,254.83 1.65,257.30"/>
    </edge>
    <edge id=":oW_3" function="internal">
        <lane id=":oW_3_0" index="0" speed="8.07" length="14.43" width="3.30" shape="7.30,251.65 3.38,251.09 0.59,249.41 -1.09,246.62 -1.65,242.70"/>
    </edge>
    <edge id=":oW_4" function="internal">
        <lane id=":oW_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="1.65,242.70 2.00,245.17 3.06,246.94 4.83,248.00 7.30,248.35"/>
    </edge>
    <edge id=":oW_5" function="internal">
        <lane id=":oW_5_0" index="0" speed="13.89" length="14.60" width="3.30" shape="1.65,242.70 1.65,257.30"/>
    </edge>
    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" speed="7.32" length="8.95" width="3.30" shape="277.24,251.65 275.07,251.98 273.29,252.98 271.88,254.63 270.85,256.95"/>
    </edge>
    <edge id=":rE_1" function="internal">
        <lane id=":rE_1_0" index="0" speed="7.32" length="8.95" width="3.30" shape="270.85,243.05 271.88,245.37 273.29,247.02 275.07,248.02 277.24,248.35"/>
    </edge>
    <edge id=":rE_2" function="internal">
        <lane id=":rE_2_0" index="0" speed="8.33" length="14.13" width="3.30" shape="270.85,243.05 271.70,246.56 271.98,250.00 271.70,253.44 270.85,256.95"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" speed="7.32" length="8.95" width="3.30" shape="248.35,277.24 248.02,275.07 247.02,273.29 245.37,271.88 243.05,270.85"/>
    </edge>
    <edge id=":rN_1" function="internal">
        <lane id=":rN_1_0" index="0" speed="7.32" length="8.95" width="3.30" shape="256.95,270.85 254.63,271.88 252.98,273.29 251.98,275.07 251.65,277.24"/>
    </edge>
    <edge id=":rN_2" function="internal">
        <lane id=":rN_2_0" index="0" speed="8.33" length="14.13" width="3.30" shape="256.95,270.85 253.44,271.70 250.00,271.98 246.56,271.70 243.05,270.85"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" speed="7.32" length="8.95" width="3.30" shape="251.65,222.76 251.98,224.93 252.98,226.71 254.63,228.12 256.95,229.15"/>
    </edge>
    <edge id=":rS_1" function="internal">
        <lane id=":rS_1_0" index="0" speed="7.32" length="8.95" width="3.30" shape="243.05,229.15 245.37,228.12 247.02,226.71 248.02,224.93 248.35,222.76"/>
    </edge>
    <edge id=":rS_2" function="internal">
        <lane id=":rS_2_0" index="0" speed="8.33" length="14.13" width="3.30" shape="243.05,229.15 246.56,228.30 250.00,228.02 253.44,228.30 256.95,229.15"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" speed="7.32" length="8.95" width="3.30" shape="229.15,256.95 228.12,254.63 226.71,252.98 224.93,251.98 222.76,251.65"/>
    </edge>
    <edge id=":rW_1" function="internal">
        <lane id=":rW_1_0" index="0" speed="8.33" length="14.13" width="3.30" shape="229.15,256.95 228.30,253.44 228.02,250.00 228.30,246.56 229.15,243.05"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" speed="7.32" length="8.95" width="3.30" shape="222.76,248.35 224.93,248.02 226.71,247.02 228.12,245.37 229.15,243.05"/>
    </edge>

    <edge id="cNE_oE" from="cNE" to="oE" priority="2" type="town1">
        <lane id="cNE_oE_0" index="0" speed="13.89" length="239.40" width="3.30" shape="498.35,496.70 498.35,257.30"/>
    </edge>
    <edge id="cNE_oN" from="cNE" to="oN" priority="2" type="town1">
        <lane id="cNE_oN_0" index="0" speed="13.89" length="239.40" width="3.30" shape="496.70,501.65 257.30,501.65"/>
    </edge>
    <edge id="cNW_oN" from="cNW" to="oN" priority="2" type="town1">
        <lane id="cNW_oN_0" index="0" speed="13.89" length="239.40" width="3.30" shape="3.30,498.35 242.70,498.35"/>
    </edge>
    <edge id="cNW_oW" from="cNW" to="oW" priority="2" type="town1">
        <lane id="cNW_oW_0" index="0" speed="13.89" length="239.40" width="3.30" shape="-1.65,496.70 -1.65,257.30"/>
    </edge>
    <edge id="cSE_oE" from="cSE" to="oE" priority="2" type="town1">
        <lane id="cSE_oE_0" index="0" speed="13.89" length="239.40" width="3.30" shape="501.65,3.30 501.65,242.70"/>
    </edge>
    <edge id="cSE_oS" from="cSE" to="oS" priority="2" type="town1">
        <lane id="cSE_oS_0" index="0" speed="13.89" length="239.40" width="3.30" shape="496.70,1.65 257.30,1.65"/>
    </edge>
    <edge id="cSW_oS" from="cSW" to="oS" priority="2" type="town1">
        <lane id="cSW_oS_0" index="0" speed="13.89" length="239.40" width="3.30" shape="3.30,-1.65 242.70,-1.65"/>
    </edge>
    <edge id="cSW_oW" from="cSW" to="oW" priority="2" type="town1">
        <lane id="cSW_oW_0" index="0" speed="13.89" length="239.40" width="3.30" shape="1.65,3.30 1.65,242.70"/>
    </edge>
    <edge id="oE_cNE" from="oE" to="cNE" priority="2" type="town1">
        <lane id="oE_cNE_0" index="0" speed="13.89" length="239.40" width="3.30" shape="501.65,257.30 501.65,496.70"/>
    </edge>
    <edge id="oE_cSE" from="oE" to="cSE" priority="2" type="town1">
        <lane id="oE_cSE_0" index="0" speed="13.89" length="239.40" width="3.30" shape="498.35,242.70 498.35,3.30"/>
    </edge>
    <edge id="oE_rE" from="oE" to="rE" priority="2" type="town1">
        <lane id="oE_rE_0" index="0" speed="13.89" length="215.46" width="3.30" shape="492.70,251.65 277.24,251.65"/>
    </edge>
    <edge id="oN_cNE" from="oN" to="cNE" priority="2" type="town1">
        <lane id="oN_cNE_0" index="0" speed="13.89" length="239.40" width="3.30" shape="257.30,498.35 496.70,498.35"/>
    </edge>
    <edge id="oN_cNW" from="oN" to="cNW" priority="2" type="town1">
        <lane id="oN_cNW_0" index="0" speed="13.89" length="239.40" width="3.30" shape="242.70,501.65 3.30,501.65"/>
    </edge>
    <edge id="oN_rN" from="oN" to="rN" priority="2" type="town1">
        <lane id="oN_rN_0" index="0" speed="13.89" length="215.46" width="3.30" shape="248.35,492.70 248.35,277.24"/>
    </edge>
    <edge id="oS_cSE" from="oS" to="cSE" priority="2" type="town1">
        <lane id="oS_cSE_0" index="0" speed="13.89" length="239.40" width="3.30" shape="257.30,-1.65 496.70,-1.65"/>
    </edge>
    <edge id="oS_cSW" from="oS" to="cSW" priority="2" type="town1">
        <lane id="oS_cSW_0" index="0" speed="13.89" length="239.40" width="3.30" shape="242.70,1.65 3.30,1.65"/>
    </edge>
    <edge id="oS_rS" from="oS" to="rS" priority="2" type="town1">
        <lane id="oS_rS_0" index="0" speed="13.89" length="215.46" width="3.30" shape="251.65,7.30 251.65,222.76"/>
    </edge>
    <edge id="oW_cNW" from="oW" to="cNW" priority="2" type="town1">
        <lane id="oW_cNW_0" index="0" speed="13.89" length="239.40" width="3.30" shape="1.65,257.30 1.65,496.70"/>
    </edge>
    <edge id="oW_cSW" from="oW" to="cSW" priority="2" type="town1">
        <lane id="oW_cSW_0" index="0" speed="13.89" length="239.40" width="3.30" shape="-1.65,242.70 -1.65,3.30"/>
    </edge>
    <edge id="oW_rW" from="oW" to="rW" priority="2" type="town1">
        <lane id="oW_rW_0" index="0" speed="13.89" length="215.46" width="3.30" shape="7.30,248.35 222.76,248.35"/>
    </edge>
    <edge id="rE_oE" from="rE" to="oE" priority="2" type="town1">
        <lane id="rE_oE_0" index="0" speed="13.89" length="215.46" width="3.30" shape="277.24,248.35 492.70,248.35"/>
    </edge>
    <edge id="rE_rN" from="rE" to="rN" priority="4" type="ring1" spreadType="center" shape="272.00,250.00 271.92,251.92 271.67,253.82 271.25,255.69 270.67,257.52 269.94,259.30 269.05,261.00 268.02,262.62 266.85,264.14 265.56,265.56 264.14,266.85 262.62,268.02 261.00,269.05 259.30,269.94 257.52,270.67 255.69,271.25 253.82,271.67 251.92,271.92 250.00,272.00">
        <lane id="rE_rN_0" index="0" speed="8.33" length="20.39" width="3.30" shape="270.85,256.95 270.67,257.52 269.94,259.30 269.05,261.00 268.02,262.62 266.85,264.14 265.56,265.56 264.14,266.85 262.62,268.02 261.00,269.05 259.30,269.94 257.52,270.67 256.95,270.85"/>
    </edge>
    <edge id="rN_oN" from="rN" to="oN" priority="2" type="town1">
        <lane id="rN_oN_0" index="0" speed="13.89" length="215.46" width="3.30" shape="251.65,277.24 251.65,492.70"/>
    </edge>
    <edge id="rN_rW" from="rN" to="rW" priority="4" type="ring1" spreadType="center" shape="250.00,272.00 248.08,271.92 246.18,271.67 244.31,271.25 242.48,270.67 240.70,269.94 239.00,269.05 237.38,268.02 235.86,266.85 234.44,265.56 233.15,264.14 231.98,262.62 230.95,261.00 230.06,259.30 229.33,257.52 228.75,255.69 228.33,253.82 228.08,251.92 228.00,250.00">
        <lane id="rN_rW_0" index="0" speed="8.33" length="20.39" width="3.30" shape="243.05,270.85 242.48,270.67 240.70,269.94 239.00,269.05 237.38,268.02 235.86,266.85 234.44,265.56 233.15,264.14 231.98,262.62 230.95,261.00 230.06,259.30 229.33,257.52 229.15,256.95"/>
    </edge>
    <edge id="rS_oS" from="rS" to="oS" priority="2" type="town1">
        <lane id="rS_oS_0" index="0" speed="13.89" length="215.46" width="3.30" shape="248.35,222.76 248.35,7.30"/>
    </edge>
    <edge id="rS_rE" from="rS" to="rE" priority="4" type="ring1" spreadType="center" shape="250.00,228.00 251.92,228.08 253.82,228.33 255.69,228.75 257.52,229.33 259.30,230.06 261.00,230.95 262.62,231.98 264.14,233.15 265.56,234.44 266.85,235.86 268.02,237.38 269.05,239.00 269.94,240.70 270.67,242.48 271.25,244.31 271.67,246.18 271.92,248.08 272.00,250.00">
        <lane id="rS_rE_0" index="0" speed="8.33" length="20.39" width="3.30" shape="256.95,229.15 257.52,229.33 259.30,230.06 261.00,230.95 262.62,231.98 264.14,233.15 265.56,234.44 266.85,235.86 268.02,237.38 269.05,239.00 269.94,240.70 270.67,242.48 270.85,243.05"/>
    </edge>
    <edge id="rW_oW" from="rW" to="oW" priority="2" type="town1">
        <lane id="rW_oW_0" index="0" speed="13.89" length="215.46" width="3.30" shape="222.76,251.65 7.30,251.65"/>
    </edge>
    <edge id="rW_rS" from="rW" to="rS" priority="4" type="ring1" spreadType="center" shape="228.00,250.00 228.08,248.08 228.33,246.18 228.75,244.31 229.33,242.48 230.06,240.70 230.95,239.00 231.98,237.38 233.15,235.86 234.44,234.44 235.86,233.15 237.38,231.98 239.00,230.95 240.70,230.06 242.48,229.33 244.31,228.75 246.18,228.33 248.08,228.08 250.00,228.00">
        <lane id="rW_rS_0" index="0" speed="8.33" length="20.39" width="3.30" shape="229.15,243.05 229.33,242.48 230.06,240.70 230.95,239.00 231.98,237.38 233.15,235.86 234.44,234.44 235.86,233.15 237.38,231.98 239.00,230.95 240.70,230.06 242.48,229.33 243.05,229.15"/>
    </edge>

    <junction id="cNE" type="priority" x="500.00" y="500.00" incLanes="oE_cNE_0 oN_cNE_0" intLanes=":cNE_0_0 :cNE_1_0" shape="503.30,496.70 496.70,496.70 496.70,503.30 498.72,503.12 500.37,502.57 501.65,501.65 502.57,500.37 503.12,498.72">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cNW" type="priority" x="0.00" y="500.00" incLanes="oN_cNW_0 oW_cNW_0" intLanes=":cNW_0_0 :cNW_1_0" shape="3.30,503.30 3.30,496.70 -3.30,496.70 -3.12,498.72 -2.57,500.37 -1.65,501.65 -0.37,502.57 1.28,503.12">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cSE" type="priority" x="500.00" y="0.00" incLanes="oE_cSE_0 oS_cSE_0" intLanes=":cSE_0_0 :cSE_1_0" shape="496.70,3.30 503.30,3.30 503.12,1.28 502.57,-0.37 501.65,-1.65 500.37,-2.57 498.72,-3.12 496.70,-3.30">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cSW" type="priority" x="0.00" y="0.00" incLanes="oW_cSW_0 oS_cSW_0" intLanes=":cSW_0_0 :cSW_1_0" shape="-3.30,3.30 3.30,3.30 3.30,-3.30 1.28,-3.12 -0.37,-2.57 -1.65,-1.65 -2.57,-0.37 -3.12,1.28">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="oE" type="priority" x="500.00" y="250.00" incLanes="cNE_oE_0 cSE_oE_0 rE_oE_0" intLanes=":oE_0_0 :oE_1_0 :oE_2_0 :oE_6_0 :oE_4_0 :oE_5_0" shape="496.70,257.30 503.30,257.30 503.30,242.70 496.70,242.70 496.26,244.92 495.70,245.70 494.92,246.26 493.92,246.59 492.70,246.70 492.70,253.30 494.92,253.74 495.70,254.30 496.26,255.08 496.59,256.08">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="oN" type="priority" x="250.00" y="500.00" incLanes="cNE_oN_0 rN_oN_0 cNW_oN_0" intLanes=":oN_0_0 :oN_6_0 :oN_2_0 :oN_3_0 :oN_4_0 :oN_5_0" shape="257.30,503.30 257.30,496.70 255.08,496.26 254.30,495.70 253.74,494.92 253.41,493.92 253.30,492.70 246.70,492.70 246.26,494.92 245.70,495.70 244.92,496.26 243.92,496.59 242.70,496.70 242.70,503.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="oS" type="priority" x="250.00" y="0.00" incLanes="rS_oS_0 cSE_oS_0 cSW_oS_0" intLanes=":oS_0_0 :oS_1_0 :oS_2_0 :oS_3_0 :oS_4_0 :oS_6_0" shape="246.70,7.30 253.30,7.30 253.74,5.08 254.30,4.30 255.08,3.74 256.08,3.41 257.30,3.30 257.30,-3.30 242.70,-3.30 242.70,3.30 244.92,3.74 245.70,4.30 246.26,5.08 246.59,6.08">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="oW" type="priority" x="0.00" y="250.00" incLanes="cNW_oW_0 rW_oW_0 cSW_oW_0" intLanes=":oW_0_0 :oW_6_0 :oW_2_0 :oW_3_0 :oW_4_0 :oW_5_0" shape="-3.30,257.30 3.30,257.30 3.74,255.08 4.30,254.30 5.08,253.74 6.08,253.41 7.30,253.30 7.30,246.70 5.08,246.26 4.30,245.70 3.74,244.92 3.41,243.92 3.30,242.70 -3.30,242.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="rE" type="priority" x="272.00" y="250.00" incLanes="oE_rE_0 rS_rE_0" intLanes=":rE_0_0 :rE_1_0 :rE_2_0" shape="277.24,253.30 277.24,246.70 275.16,246.29 274.32,245.77 273.60,245.04 273.01,244.11 272.55,242.97 269.14,243.13 270.22,245.86 270.88,248.08 271.10,250.00 270.88,251.92 270.22,254.14 269.14,256.87 272.55,257.03 273.60,254.96 274.32,254.23 275.16,253.71 276.14,253.40">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="250.00" y="272.00" incLanes="oN_rN_0 rE_rN_0" intLanes=":rN_0_0 :rN_1_0 :rN_2_0" shape="246.70,277.24 253.30,277.24 253.71,275.16 254.23,274.32 254.96,273.60 255.89,273.01 257.03,272.55 256.87,269.14 254.14,270.22 251.92,270.88 250.00,271.10 248.08,270.88 245.86,270.22 243.13,269.14 242.97,272.55 245.04,273.60 245.77,274.32 246.29,275.16 246.60,276.14">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="250.00" y="228.00" incLanes="oS_rS_0 rW_rS_0" intLanes=":rS_0_0 :rS_1_0 :rS_2_0" shape="256.87,230.86 257.03,227.45 254.96,226.40 254.23,225.68 253.71,224.84 253.40,223.86 253.30,222.76 246.70,222.76 246.29,224.84 245.77,225.68 245.04,226.40 244.11,226.99 242.97,227.45 243.13,230.86 245.86,229.78 248.08,229.12 250.00,228.90 251.92,229.12 254.14,229.78">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="228.00" y="250.00" incLanes="rN_rW_0 oW_rW_0" intLanes=":rW_0_0 :rW_1_0 :rW_2_0" shape="227.45,257.03 230.86,256.87 229.78,254.14 229.12,251.92 228.90,250.00 229.12,248.08 229.78,245.86 230.86,243.13 227.45,242.97 226.40,245.04 225.68,245.77 224.84,246.29 223.86,246.60 222.76,246.70 222.76,253.30 224.84,253.71 225.68,254.23 226.40,254.96 226.99,255.89">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>

    <junction id=":oE_6_0" type="internal" x="500.96" y="246.84" incLanes=":oE_3_0 cNE_oE_0" intLanes=":oE_0_0 :oE_1_0 :oE_5_0"/>
    <junction id=":oN_6_0" type="internal" x="253.16" y="500.96" incLanes=":oN_1_0 cNW_oN_0" intLanes=":oN_3_0 :oN_4_0 :oN_5_0"/>
    <junction id=":oS_6_0" type="internal" x="246.84" y="-0.96" incLanes=":oS_5_0 cSE_oS_0" intLanes=":oS_1_0 :oS_2_0 :oS_3_0"/>
    <junction id=":oW_6_0" type="internal" x="-0.96" y="253.16" incLanes=":oW_1_0 cSW_oW_0" intLanes=":oW_3_0 :oW_4_0 :oW_5_0"/>

    <connection from="cNE_oE" to="oE_rE" fromLane="0" toLane="0" via=":oE_0_0" dir="r" state="M"/>
    <connection from="cNE_oE" to="oE_cSE" fromLane="0" toLane="0" via=":oE_1_0" dir="s" state="M"/>
    <connection from="cNE_oN" to="oN_cNW" fromLane="0" toLane="0" via=":oN_0_0" dir="s" state="M"/>
    <connection from="cNE_oN" to="oN_rN" fromLane="0" toLane="0" via=":oN_1_0" dir="l" state="m"/>
    <connection from="cNW_oN" to="oN_rN" fromLane="0" toLane="0" via=":oN_4_0" dir="r" state="M"/>
    <connection from="cNW_oN" to="oN_cNE" fromLane="0" toLane="0" via=":oN_5_0" dir="s" state="M"/>
    <connection from="cNW_oW" to="oW_cSW" fromLane="0" toLane="0" via=":oW_0_0" dir="s" state="M"/>
    <connection from="cNW_oW" to="oW_rW" fromLane="0" toLane="0" via=":oW_1_0" dir="l" state="m"/>
    <connection from="cSE_oE" to="oE_cNE" fromLane="0" toLane="0" via=":oE_2_0" dir="s" state="M"/>
    <connection from="cSE_oE" to="oE_rE" fromLane="0" toLane="0" via=":oE_3_0" dir="l" state="m"/>
    <connection from="cSE_oS" to="oS_rS" fromLane="0" toLane="0" via=":oS_2_0" dir="r" state="M"/>
    <connection from="cSE_oS" to="oS_cSW" fromLane="0" toLane="0" via=":oS_3_0" dir="s" state="M"/>
    <connection from="cSW_oS" to="oS_cSE" fromLane="0" toLane="0" via=":oS_4_0" dir="s" state="M"/>
    <connection from="cSW_oS" to="oS_rS" fromLane="0" toLane="0" via=":oS_5_0" dir="l" state="m"/>
    <connection from="cSW_oW" to="oW_rW" fromLane="0" toLane="0" via=":oW_4_0" dir="r" state="M"/>
    <connection from="cSW_oW" to="oW_cNW" fromLane="0" toLane="0" via=":oW_5_0" dir="s" state="M"/>
    <connection from="oE_cNE" to="cNE_oN" fromLane="0" toLane="0" via=":cNE_0_0" dir="l" state="M"/>
    <connection from="oE_cSE" to="cSE_oS" fromLane="0" toLane="0" via=":cSE_0_0" dir="r" state="M"/>
    <connection from="oE_rE" to="rE_rN" fromLane="0" toLane="0" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="oN_cNE" to="cNE_oE" fromLane="0" toLane="0" via=":cNE_1_0" dir="r" state="M"/>
    <connection from="oN_cNW" to="cNW_oW" fromLane="0" toLane="0" via=":cNW_0_0" dir="l" state="M"/>
    <connection from="oN_rN" to="rN_rW" fromLane="0" toLane="0" via=":rN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="oS_cSE" to="cSE_oE" fromLane="0" toLane="0" via=":cSE_1_0" dir="l" state="M"/>
    <connection from="oS_cSW" to="cSW_oW" fromLane="0" toLane="0" via=":cSW_1_0" dir="r" state="M"/>
    <connection from="oS_rS" to="rS_rE" fromLane="0" toLane="0" via=":rS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="oW_cNW" to="cNW_oN" fromLane="0" toLane="0" via=":cNW_1_0" dir="r" state="M"/>
    <connection from="oW_cSW" to="cSW_oS" fromLane="0" toLane="0" via=":cSW_0_0" dir="l" state="M"/>
    <connection from="oW_rW" to="rW_rS" fromLane="0" toLane="0" via=":rW_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="rE_oE" to="oE_cSE" fromLane="0" toLane="0" via=":oE_4_0" dir="r" state="m"/>
    <connection from="rE_oE" to="oE_cNE" fromLane="0" toLane="0" via=":oE_5_0" dir="l" state="m"/>
    <connection from="rE_rN" to="rN_oN" fromLane="0" toLane="0" via=":rN_1_0" dir="r" state="M"/>
    <connection from="rE_rN" to="rN_rW" fromLane="0" toLane="0" via=":rN_2_0" dir="s" state="M"/>
    <connection from="rN_oN" to="oN_cNE" fromLane="0" toLane="0" via=":oN_2_0" dir="r" state="m"/>
    <connection from="rN_oN" to="oN_cNW" fromLane="0" toLane="0" via=":oN_3_0" dir="l" state="m"/>
    <connection from="rN_rW" to="rW_oW" fromLane="0" toLane="0" via=":rW_0_0" dir="r" state="M"/>
    <connection from="rN_rW" to="rW_rS" fromLane="0" toLane="0" via=":rW_1_0" dir="s" state="M"/>
    <connection from="rS_oS" to="oS_cSW" fromLane="0" toLane="0" via=":oS_0_0" dir="r" state="m"/>
    <connection from="rS_oS" to="oS_cSE" fromLane="0" toLane="0" via=":oS_1_0" dir="l" state="m"/>
    <connection from="rS_rE" to="rE_oE" fromLane="0" toLane="0" via=":rE_1_0" dir="r" state="M"/>
    <connection from="rS_rE" to="rE_rN" fromLane="0" toLane="0" via=":rE_2_0" dir="s" state="M"/>
    <connection from="rW_oW" to="oW_cNW" fromLane="0" toLane="0" via=":oW_2_0" dir="r" state="m"/>
    <connection from="rW_oW" to="oW_cSW" fromLane="0" toLane="0" via=":oW_3_0" dir="l" state="m"/>
    <connection from="rW_rS" to="rS_oS" fromLane="0" toLane="0" via=":rS_1_0" dir="r" state="M"/>
    <connection from="rW_rS" to="rS_rE" fromLane="0" toLane="0" via=":rS_2_0" dir="s" state="M"/>

    <connection from=":cNE_0" to="cNE_oN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cNE_1" to="cNE_oE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cNW_0" to="cNW_oW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cNW_1" to="cNW_oN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cSE_0" to="cSE_oS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cSE_1" to="cSE_oE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cSW_0" to="cSW_oS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cSW_1" to="cSW_oW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":oE_0" to="oE_rE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":oE_1" to="oE_cSE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":oE_2" to="oE_cNE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":oE_3" to="oE_rE" fromLane="0" toLane="0" via=":oE_6_0" dir="l" state="m"/>
    <connection from=":oE_6" to="oE_rE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":oE_4" to="oE_cSE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":oE_5" to="oE_cNE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":oN_0" to="oN_cNW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":oN_1" to="oN_rN" fromLane="0" toLane="0" via=":oN_6_0" dir="l" state="m"/>
    <connection from=":oN_6" to="oN_rN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":oN_2" to="oN_cNE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":oN_3" to="oN_cNW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":oN_4" to="oN_rN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":oN_5" to="oN_cNE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":oS_0" to="oS_cSW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":oS_1" to="oS_cSE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":oS_2" to="oS_rS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":oS_3" to="oS_cSW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":oS_4" to="oS_cSE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":oS_5" to="oS_rS" fromLane="0" toLane="0" via=":oS_6_0" dir="l" state="m"/>
    <connection from=":oS_6" to="oS_rS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":oW_0" to="oW_cSW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":oW_1" to="oW_rW" fromLane="0" toLane="0" via=":oW_6_0" dir="l" state="m"/>
    <connection from=":oW_6" to="oW_rW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":oW_2" to="oW_cNW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":oW_3" to="oW_cSW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":oW_4" to="oW_rW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":oW_5" to="oW_cNW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_0" to="rE_rN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE_1" to="rE_oE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE_2" to="rE_rN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_0" to="rN_rW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN_1" to="rN_oN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN_2" to="rN_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_0" to="rS_rE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS_1" to="rS_oS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS_2" to="rS_rE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_0" to="rW_oW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW_1" to="rW_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_2" to="rW_rS" fromLane="0" toLane="0" dir="r" state="M"/>

    <roundabout nodes="rE rN rS rW" edges="rE_rN rN_rW rS_rE rW_rS"/>

</net>
