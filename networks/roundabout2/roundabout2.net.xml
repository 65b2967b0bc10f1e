<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by networks/build.py with Eclipse SUMO netconvert 1.28.0
     inputs: roundabout2.nod.xml roundabout2.edg.xml ../common.typ.xml
     options: no-internal-links=false roundabouts.guess=false no-turnarounds=true junctions.corner-detail=5 tls.default-type=static lefthand=false precision=2 -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="266.30,226.52" convBoundary="0.00,0.00,532.60,506.52" origBoundary="-266.30,-226.52,266.30,280.00" projParameter="!"/>

    <type id="ring2" priority="4" numLanes="2" speed="8.33" width="3.30"/>
    <type id="town1" priority="2" numLanes="1" speed="13.89" width="3.30"/>
    <type id="town2" priority="3" numLanes="2" speed="13.89" width="3.30"/>

    <edge id=":o0_0" function="internal">
        <lane id=":o0_0_0" index="0" speed="12.51" length="27.47" width="3.30" shape="279.05,499.30 272.67,502.77 266.30,503.93 259.93,502.77 253.55,499.30"/>
    </edge>
    <edge id=":o0_1" function="internal">
        <lane id=":o0_1_0" index="0" speed="8.24" length="22.29" width="3.30" shape="279.05,499.30 272.75,502.87 268.25,503.12 265.55,500.04 264.65,493.65"/>
    </edge>
    <edge id=":o0_2" function="internal">
        <lane id=":o0_2_0" index="0" speed="5.62" length="9.51" width="3.30" shape="271.25,493.65 271.62,496.55 272.71,498.01 274.54,498.04 277.11,496.63"/>
    </edge>
    <edge id=":o0_3" function="internal">
        <lane id=":o0_3_0" index="0" speed="8.24" length="22.29" width="3.30" shape="267.95,493.65 267.05,500.04 264.35,503.12 259.85,502.87 253.55,499.30"/>
    </edge>
    <edge id=":o0_4" function="internal">
        <lane id=":o0_4_0" index="0" speed="5.62" length="9.51" width="3.30" shape="255.49,496.63 258.06,498.04 259.89,498.01 260.98,496.55 261.35,493.65"/>
    </edge>
    <edge id=":o0_5" function="internal">
        <lane id=":o0_5_0" index="0" speed="11.55" length="23.29" width="3.30" shape="255.49,496.63 260.90,499.57 266.30,500.55 271.70,499.57 277.11,496.63"/>
    </edge>
    <edge id=":o1_0" function="internal">
        <lane id=":o1_0_0" index="0" speed="12.51" length="27.47" width="3.30" shape="10.81,322.93 5.53,317.94 2.46,312.24 1.60,305.82 2.93,298.69"/>
    </edge>
    <edge id=":o1_1" function="internal">
        <lane id=":o1_1_0" index="0" speed="8.24" length="22.29" width="3.30" shape="10.81,322.93 5.47,318.04 3.84,313.84 5.93,310.32 11.73,307.49"/>
    </edge>
    <edge id=":o1_2" function="internal">
        <lane id=":o1_2_0" index="0" speed="5.62" length="9.51" width="3.30" shape="13.77,313.77 11.13,315.01 10.07,316.51 10.61,318.26 12.75,320.26"/>
    </edge>
    <edge id=":o1_3" function="internal">
        <lane id=":o1_3_0" index="0" speed="8.24" length="22.29" width="3.30" shape="12.75,310.63 6.39,311.75 2.64,310.13 1.48,305.78 2.93,298.69"/>
    </edge>
    <edge id=":o1_4" function="internal">
        <lane id=":o1_4_0" index="0" speed="5.62" length="9.51" width="3.30" shape="6.07,299.71 5.52,302.58 6.11,304.31 7.84,304.90 10.71,304.35"/>
    </edge>
    <edge id=":o1_5" function="internal">
        <lane id=":o1_5_0" index="0" speed="11.55" length="23.29" width="3.30" shape="6.07,299.71 4.94,305.76 5.67,311.20 8.28,316.03 12.75,320.26"/>
    </edge>
    <edge id=":o2_0" function="internal">
        <lane id=":o2_0_0" index="0" speed="5.62" length="9.51" width="3.30" shape="105.28,13.33 103.28,11.19 101.53,10.65 100.04,11.71 98.79,14.35"/>
    </edge>
    <edge id=":o2_1" function="internal">
        <lane id=":o2_1_0" index="0" speed="8.24" length="22.29" width="3.30" shape="107.95,11.39 104.92,5.68 105.30,1.61 109.08,-0.84 116.28,-1.65"/>
    </edge>
    <edge id=":o2_2" function="internal">
        <lane id=":o2_2_0" index="0" speed="5.62" length="9.51" width="3.30" shape="116.28,1.65 113.38,2.02 111.91,3.11 111.88,4.94 113.29,7.51"/>
    </edge>
    <edge id=":o2_3" function="internal">
        <lane id=":o2_3_0" index="0" speed="11.55" length="23.29" width="3.30" shape="116.28,1.65 110.17,2.44 105.23,4.83 101.43,8.80 98.79,14.35"/>
    </edge>
    <edge id=":o2_4" function="internal">
        <lane id=":o2_4_0" index="0" speed="12.51" length="27.47" width="3.30" shape="95.65,13.33 98.77,6.78 103.24,2.10 109.08,-0.71 116.28,-1.65"/>
    </edge>
    <edge id=":o2_5" function="internal">
        <lane id=":o2_5_0" index="0" speed="8.24" length="22.29" width="3.30" shape="95.65,13.33 98.65,6.74 102.14,3.90 106.14,4.80 110.62,9.45"/>
    </edge>
    <edge id=":o3_0" function="internal">
        <lane id=":o3_0_0" index="0" speed="5.62" length="9.51" width="3.30" shape="433.81,14.35 432.56,11.71 431.07,10.65 429.32,11.19 427.32,13.33"/>
    </edge>
    <edge id=":o3_1" function="internal">
        <lane id=":o3_1_0" index="0" speed="11.55" length="23.29" width="3.30" shape="433.81,14.35 431.17,8.80 427.37,4.83 422.43,2.44 416.32,1.65"/>
    </edge>
    <edge id=":o3_2" function="internal">
        <lane id=":o3_2_0" index="0" speed="12.51" length="27.47" width="3.30" shape="416.32,-1.65 423.52,-0.71 429.36,2.10 433.83,6.78 436.95,13.33"/>
    </edge>
    <edge id=":o3_3" function="internal">
        <lane id=":o3_3_0" index="0" speed="8.24" length="22.29" width="3.30" shape="416.32,-1.65 423.52,-0.84 427.30,1.61 427.68,5.68 424.65,11.39"/>
    </edge>
    <edge id=":o3_4" function="internal">
        <lane id=":o3_4_0" index="0" speed="5.62" length="9.51" width="3.30" shape="419.31,7.51 420.72,4.94 420.69,3.11 419.22,2.02 416.32,1.65"/>
    </edge>
    <edge id=":o3_5" function="internal">
        <lane id=":o3_5_0" index="0" speed="8.24" length="22.29" width="3.30" shape="421.98,9.45 426.46,4.80 430.46,3.90 433.95,6.74 436.95,13.33"/>
    </edge>
    <edge id=":o4_0" function="internal">
        <lane id=":o4_0_0" index="0" speed="12.51" length="27.47" width="3.30" shape="529.67,298.69 531.00,305.82 530.14,312.24 527.07,317.94 521.79,322.93"/>
    </edge>
    <edge id=":o4_1" function="internal">
        <lane id=":o4_1_0" index="0" speed="8.24" length="22.29" width="3.30" shape="529.67,298.69 531.12,305.78 529.96,310.13 526.21,311.75 519.85,310.63"/>
    </edge>
    <edge id=":o4_2" function="internal">
        <lane id=":o4_2_0" index="0" speed="5.62" length="9.51" width="3.30" shape="521.89,304.35 524.76,304.90 526.49,304.31 527.08,302.58 526.53,299.71"/>
    </edge>
    <edge id=":o4_3" function="internal">
        <lane id=":o4_3_0" index="0" speed="8.24" length="22.29" width="3.30" shape="520.87,307.49 526.67,310.32 528.76,313.84 527.13,318.04 521.79,322.93"/>
    </edge>
    <edge id=":o4_4" function="internal">
        <lane id=":o4_4_0" index="0" speed="5.62" length="9.51" width="3.30" shape="519.85,320.26 521.99,318.26 522.53,316.51 521.47,315.01 518.83,313.77"/>
    </edge>
    <edge id=":o4_5" function="internal">
        <lane id=":o4_5_0" index="0" speed="11.55" length="23.29" width="3.30" shape="519.85,320.26 524.32,316.03 526.93,311.20 527.66,305.76 526.53,299.71"/>
    </edge>
    <edge id=":r0_0" function="internal">
        <lane id=":r0_0_0" index="0" speed="7.31" length="9.03" width="3.30" shape="261.35,262.96 261.02,260.72 260.03,258.89 258.39,257.47 256.09,256.47"/>
        <lane id=":r0_0_1" index="1" speed="9.29" length="13.86" width="3.30" shape="264.65,262.96 264.13,259.85 262.56,257.16 259.94,254.88 256.27,253.01"/>
    </edge>
    <edge id=":r0_2" function="internal">
        <lane id=":r0_2_0" index="0" speed="7.31" length="9.03" width="3.30" shape="276.51,256.47 274.21,257.47 272.57,258.89 271.58,260.72 271.25,262.96"/>
        <lane id=":r0_2_1" index="1" speed="8.13" length="11.36" width="3.30" shape="276.51,256.47 272.77,257.85 270.09,259.39 268.49,261.10 267.95,262.96"/>
    </edge>
    <edge id=":r0_4" function="internal">
        <lane id=":r0_4_0" index="0" speed="8.33" length="20.91" width="3.30" shape="276.51,256.47 270.63,258.10 266.30,258.64 261.97,258.10 256.09,256.47"/>
        <lane id=":r0_4_1" index="1" speed="8.33" length="20.91" width="3.30" shape="276.33,253.01 270.58,255.08 266.30,255.77 262.02,255.08 256.27,253.01"/>
    </edge>
    <edge id=":r1_0" function="internal">
        <lane id=":r1_0_0" index="0" speed="7.31" length="9.07" width="3.30" shape="240.98,245.51 239.32,243.62 237.46,242.49 235.40,242.11 233.15,242.50"/>
        <lane id=":r1_0_1" index="1" speed="8.13" length="11.41" width="3.30" shape="240.98,245.51 238.52,242.36 236.22,240.28 234.09,239.28 232.13,239.36"/>
    </edge>
    <edge id=":r1_2" function="internal">
        <lane id=":r1_2_0" index="0" speed="8.33" length="20.97" width="3.30" shape="240.98,245.51 237.62,240.40 235.77,236.44 234.93,232.14 234.66,226.04"/>
        <lane id=":r1_2_1" index="1" speed="8.33" length="20.97" width="3.30" shape="244.23,244.28 240.47,239.45 238.49,235.57 237.83,231.26 238.01,225.13"/>
    </edge>
    <edge id=":r1_4" function="internal">
        <lane id=":r1_4_0" index="0" speed="7.33" length="9.07" width="3.30" shape="230.09,233.08 232.13,232.07 233.58,230.56 234.42,228.55 234.66,226.04"/>
        <lane id=":r1_4_1" index="1" speed="9.29" length="13.91" width="3.30" shape="231.11,236.22 233.93,234.75 236.01,232.41 237.38,229.21 238.01,225.13"/>
    </edge>
    <edge id=":r2_0" function="internal">
        <lane id=":r2_0_0" index="0" speed="7.31" length="9.05" width="3.30" shape="248.88,194.12 250.47,195.75 252.35,196.65 254.52,196.83 256.97,196.28"/>
        <lane id=":r2_0_1" index="1" speed="9.31" length="13.88" width="3.30" shape="246.21,196.06 248.46,198.27 251.32,199.52 254.79,199.83 258.86,199.19"/>
    </edge>
    <edge id=":r2_2" function="internal">
        <lane id=":r2_2_0" index="0" speed="7.32" length="9.04" width="3.30" shape="240.43,208.30 241.70,206.13 242.20,204.01 241.92,201.95 240.87,199.94"/>
        <lane id=":r2_2_1" index="1" speed="8.14" length="11.38" width="3.30" shape="240.43,208.30 242.65,204.98 243.91,202.15 244.21,199.82 243.54,198.00"/>
    </edge>
    <edge id=":r2_4" function="internal">
        <lane id=":r2_4_0" index="0" speed="8.33" length="20.94" width="3.30" shape="240.43,208.30 244.23,203.52 247.42,200.54 251.25,198.43 256.97,196.28"/>
        <lane id=":r2_4_1" index="1" speed="8.33" length="20.94" width="3.30" shape="242.61,211.00 246.05,205.94 249.12,202.86 252.99,200.89 258.86,199.19"/>
    </edge>
    <edge id=":r3_0" function="internal">
        <lane id=":r3_0_0" index="0" speed="7.32" length="9.04" width="3.30" shape="291.73,199.94 290.68,201.95 290.40,204.01 290.90,206.13 292.17,208.30"/>
        <lane id=":r3_0_1" index="1" speed="9.29" length="13.89" width="3.30" shape="289.06,198.00 287.65,200.83 287.33,203.94 288.12,207.33 289.99,211.00"/>
    </edge>
    <edge id=":r3_2" function="internal">
        <lane id=":r3_2_0" index="0" speed="7.31" length="9.05" width="3.30" shape="275.63,196.28 278.08,196.83 280.25,196.65 282.13,195.75 283.72,194.12"/>
        <lane id=":r3_2_1" index="1" speed="8.13" length="11.39" width="3.30" shape="275.63,196.28 279.47,197.38 282.54,197.71 284.85,197.27 286.39,196.06"/>
    </edge>
    <edge id=":r3_4" function="internal">
        <lane id=":r3_4_0" index="0" speed="8.33" length="20.94" width="3.30" shape="275.63,196.28 281.35,198.43 285.18,200.54 288.37,203.52 292.17,208.30"/>
        <lane id=":r3_4_1" index="1" speed="8.33" length="20.94" width="3.30" shape="273.74,199.19 279.61,200.89 283.48,202.86 286.55,205.94 289.99,211.00"/>
    </edge>
    <edge id=":r4_0" function="internal">
        <lane id=":r4_0_0" index="0" speed="7.31" length="9.07" width="3.30" shape="299.45,242.50 297.20,242.11 295.14,242.49 293.28,243.62 291.62,245.51"/>
        <lane id=":r4_0_1" index="1" speed="9.32" length="13.90" width="3.30" shape="300.47,239.36 297.35,238.90 294.30,239.56 291.31,241.36 288.37,244.28"/>
    </edge>
    <edge id=":r4_2" function="internal">
        <lane id=":r4_2_0" index="0" speed="7.33" length="9.07" width="3.30" shape="297.94,226.04 298.18,228.55 299.02,230.56 300.47,232.07 302.51,233.08"/>
        <lane id=":r4_2_1" index="1" speed="8.14" length="11.40" width="3.30" shape="297.94,226.04 298.09,230.04 298.74,233.07 299.87,235.13 301.49,236.22"/>
    </edge>
    <edge id=":r4_4" function="internal">
        <lane id=":r4_4_0" index="0" speed="8.33" length="20.97" width="3.30" shape="297.94,226.04 297.67,232.14 296.83,236.44 294.98,240.40 291.62,245.51"/>
        <lane id=":r4_4_1" index="1" speed="8.33" length="20.97" width="3.30" shape="294.59,225.13 294.77,231.26 294.11,235.57 292.13,239.45 288.37,244.28"/>
    </edge>

    <edge id="o0_o1" from="o0" to="o1" priority="2" type="town1">
        <lane id="o0_o1_0" index="0" speed="13.89" length="300.05" width="3.30" shape="253.55,499.30 10.81,322.93"/>
    </edge>
    <edge id="o0_o4" from="o0" to="o4" priority="2" type="town1">
        <lane id="o0_o4_0" index="0" speed="13.89" length="300.05" width="3.30" shape="277.11,496.63 519.85,320.26"/>
    </edge>
    <edge id="o0_r0" from="o0" to="r0" priority="3" type="town2">
        <lane id="o0_r0_0" index="0" speed="13.89" length="230.68" width="3.30" shape="261.35,493.65 261.35,262.96"/>
        <lane id="o0_r0_1" index="1" speed="13.89" length="230.68" width="3.30" shape="264.65,493.65 264.65,262.96"/>
    </edge>
    <edge id="o1_o0" from="o1" to="o0" priority="2" type="town1">
        <lane id="o1_o0_0" index="0" speed="13.89" length="300.05" width="3.30" shape="12.75,320.26 255.49,496.63"/>
    </edge>
    <edge id="o1_o2" from="o1" to="o2" priority="2" type="town1">
        <lane id="o1_o2_0" index="0" speed="13.89" length="300.04" width="3.30" shape="2.93,298.69 95.65,13.33"/>
    </edge>
    <edge id="o1_r1" from="o1" to="r1" priority="3" type="town2">
        <lane id="o1_r1_0" index="0" speed="13.89" length="230.67" width="3.30" shape="10.71,304.35 230.09,233.08"/>
        <lane id="o1_r1_1" index="1" speed="13.89" length="230.67" width="3.30" shape="11.73,307.49 231.11,236.22"/>
    </edge>
    <edge id="o2_o1" from="o2" to="o1" priority="2" type="town1">
        <lane id="o2_o1_0" index="0" speed="13.89" length="300.04" width="3.30" shape="98.79,14.35 6.07,299.71"/>
    </edge>
    <edge id="o2_o3" from="o2" to="o3" priority="2" type="town1">
        <lane id="o2_o3_0" index="0" speed="13.89" length="300.05" width="3.30" shape="116.28,-1.65 416.32,-1.65"/>
    </edge>
    <edge id="o2_r2" from="o2" to="r2" priority="3" type="town2">
        <lane id="o2_r2_0" index="0" speed="13.89" length="230.67" width="3.30" shape="113.29,7.51 248.88,194.12"/>
        <lane id="o2_r2_1" index="1" speed="13.89" length="230.67" width="3.30" shape="110.62,9.45 246.21,196.06"/>
    </edge>
    <edge id="o3_o2" from="o3" to="o2" priority="2" type="town1">
        <lane id="o3_o2_0" index="0" speed="13.89" length="300.05" width="3.30" shape="416.32,1.65 116.28,1.65"/>
    </edge>
    <edge id="o3_o4" from="o3" to="o4" priority="2" type="town1">
        <lane id="o3_o4_0" index="0" speed="13.89" length="300.04" width="3.30" shape="436.95,13.33 529.67,298.69"/>
    </edge>
    <edge id="o3_r3" from="o3" to="r3" priority="3" type="town2">
        <lane id="o3_r3_0" index="0" speed="13.89" length="230.67" width="3.30" shape="427.32,13.33 291.73,199.94"/>
        <lane id="o3_r3_1" index="1" speed="13.89" length="230.67" width="3.30" shape="424.65,11.39 289.06,198.00"/>
    </edge>
    <edge id="o4_o0" from="o4" to="o0" priority="2" type="town1">
        <lane id="o4_o0_0" index="0" speed="13.89" length="300.05" width="3.30" shape="521.79,322.93 279.05,499.30"/>
    </edge>
    <edge id="o4_o3" from="o4" to="o3" priority="2" type="town1">
        <lane id="o4_o3_0" index="0" speed="13.89" length="300.04" width="3.30" shape="526.53,299.71 433.81,14.35"/>
    </edge>
    <edge id="o4_r4" from="o4" to="r4" priority="3" type="town2">
        <lane id="o4_r4_0" index="0" speed="13.89" length="230.67" width="3.30" shape="518.83,313.77 299.45,242.50"/>
        <lane id="o4_r4_1" index="1" speed="13.89" length="230.67" width="3.30" shape="519.85,310.63 300.47,239.36"/>
    </edge>
    <edge id="r0_o0" from="r0" to="o0" priority="3" type="town2">
        <lane id="r0_o0_0" index="0" speed="13.89" length="230.68" width="3.30" shape="271.25,262.96 271.25,493.65"/>
        <lane id="r0_o0_1" index="1" speed="13.89" length="230.68" width="3.30" shape="267.95,262.96 267.95,493.65"/>
    </edge>
    <edge id="r0_r1" from="r0" to="r1" priority="4" type="ring2" spreadType="center" shape="266.30,256.52 263.79,256.41 261.30,256.10 258.84,255.58 256.43,254.85 254.10,253.93 251.85,252.81 249.70,251.51 247.67,250.03 245.76,248.39 244.01,246.59 242.40,244.66 240.97,242.59 239.71,240.42 238.64,238.15 237.77,235.79">
        <lane id="r0_r1_0" index="0" speed="8.33" length="17.00" width="3.30" shape="256.09,256.47 255.89,256.41 253.43,255.44 251.05,254.26 248.79,252.89 246.64,251.32 244.63,249.59 242.78,247.70 241.09,245.66 240.98,245.51"/>
        <lane id="r0_r1_1" index="1" speed="8.33" length="17.00" width="3.30" shape="256.27,253.01 254.77,252.42 252.65,251.36 250.61,250.13 248.70,248.74 246.89,247.19 245.24,245.48 244.23,244.28"/>
    </edge>
    <edge id="r1_o1" from="r1" to="o1" priority="3" type="town2">
        <lane id="r1_o1_0" index="0" speed="13.89" length="230.67" width="3.30" shape="233.15,242.50 13.77,313.77"/>
        <lane id="r1_o1_1" index="1" speed="13.89" length="230.67" width="3.30" shape="232.13,239.36 12.75,310.63"/>
    </edge>
    <edge id="r1_r2" from="r1" to="r2" priority="4" type="ring2" spreadType="center" shape="237.77,235.79 237.09,233.37 236.62,230.90 236.36,228.40 236.31,225.89 236.46,223.38 236.83,220.90 237.41,218.45 238.18,216.06 239.16,213.75 240.32,211.52 241.67,209.40 243.18,207.40 244.87,205.53 246.70,203.81 248.67,202.25">
        <lane id="r1_r2_0" index="0" speed="8.33" length="16.99" width="3.30" shape="234.66,226.04 234.66,225.86 234.82,223.21 235.21,220.59 235.82,218.01 236.63,215.48 237.67,213.05 238.89,210.69 240.31,208.46 240.43,208.30"/>
        <lane id="r1_r2_1" index="1" speed="8.33" length="16.99" width="3.30" shape="238.01,225.13 238.10,223.55 238.45,221.21 239.00,218.89 239.73,216.64 240.65,214.45 241.75,212.35 242.61,211.00"/>
    </edge>
    <edge id="r2_o2" from="r2" to="o2" priority="3" type="town2">
        <lane id="r2_o2_0" index="0" speed="13.89" length="230.67" width="3.30" shape="240.87,199.94 105.28,13.33"/>
        <lane id="r2_o2_1" index="1" speed="13.89" length="230.67" width="3.30" shape="243.54,198.00 107.95,11.39"/>
    </edge>
    <edge id="r2_r3" from="r2" to="r3" priority="4" type="ring2" spreadType="center" shape="248.67,202.25 250.76,200.86 252.96,199.65 255.26,198.63 257.63,197.80 260.06,197.18 262.54,196.76 265.04,196.55 267.56,196.55 270.06,196.76 272.54,197.18 274.97,197.80 277.34,198.63 279.64,199.65 281.84,200.86 283.93,202.25">
        <lane id="r2_r3_0" index="0" speed="8.33" length="16.99" width="3.30" shape="256.97,196.28 257.15,196.22 259.72,195.56 262.33,195.12 264.97,194.90 267.63,194.90 270.27,195.12 272.88,195.56 275.45,196.22 275.63,196.28"/>
        <lane id="r2_r3_1" index="1" speed="8.33" length="16.99" width="3.30" shape="258.86,199.19 260.40,198.80 262.75,198.40 265.11,198.20 267.49,198.20 269.85,198.40 272.20,198.80 273.74,199.19"/>
    </edge>
    <edge id="r3_o3" from="r3" to="o3" priority="3" type="town2">
        <lane id="r3_o3_0" index="0" speed="13.89" length="230.67" width="3.30" shape="283.72,194.12 419.31,7.51"/>
        <lane id="r3_o3_1" index="1" speed="13.89" length="230.67" width="3.30" shape="286.39,196.06 421.98,9.45"/>
    </edge>
    <edge id="r3_r4" from="r3" to="r4" priority="4" type="ring2" spreadType="center" shape="283.93,202.25 285.90,203.81 287.73,205.53 289.42,207.40 290.93,209.40 292.28,211.52 293.44,213.75 294.42,216.06 295.19,218.45 295.77,220.90 296.14,223.38 296.29,225.89 296.24,228.40 295.98,230.90 295.51,233.37 294.83,235.79">
        <lane id="r3_r4_0" index="0" speed="8.33" length="16.99" width="3.30" shape="292.17,208.30 292.29,208.46 293.71,210.69 294.93,213.05 295.97,215.48 296.78,218.01 297.39,220.59 297.78,223.21 297.94,225.86 297.94,226.04"/>
        <lane id="r3_r4_1" index="1" speed="8.33" length="16.99" width="3.30" shape="289.99,211.00 290.85,212.35 291.95,214.45 292.87,216.64 293.60,218.89 294.15,221.21 294.50,223.55 294.59,225.13"/>
    </edge>
    <edge id="r4_o4" from="r4" to="o4" priority="3" type="town2">
        <lane id="r4_o4_0" index="0" speed="13.89" length="230.67" width="3.30" shape="302.51,233.08 521.89,304.35"/>
        <lane id="r4_o4_1" index="1" speed="13.89" length="230.67" width="3.30" shape="301.49,236.22 520.87,307.49"/>
    </edge>
    <edge id="r4_r0" from="r4" to="r0" priority="4" type="ring2" spreadType="center" shape="294.83,235.79 293.96,238.15 292.89,240.42 291.63,242.59 290.20,244.66 288.59,246.59 286.84,248.39 284.93,250.03 282.90,251.51 280.75,252.81 278.50,253.93 276.17,254.85 273.76,255.58 271.30,256.10 268.81,256.41 266.30,256.52">
        <lane id="r4_r0_0" index="0" speed="8.33" length="17.00" width="3.30" shape="291.62,245.51 291.51,245.66 289.82,247.70 287.97,249.59 285.96,251.32 283.81,252.89 281.55,254.26 279.17,255.44 276.71,256.41 276.51,256.47"/>
        <lane id="r4_r0_1" index="1" speed="8.33" length="17.00" width="3.30" shape="288.37,244.28 287.36,245.48 285.71,247.19 283.90,248.74 281.99,250.13 279.95,251.36 277.83,252.42 276.33,253.01"/>
    </edge>

    <junction id="o0" type="priority" x="266.30" y="506.52" incLanes="o4_o0_0 r0_o0_0 r0_o0_1 o1_o0_0" intLanes=":o0_0_0 :o0_1_0 :o0_2_0 :o0_3_0 :o0_4_0 :o0_5_0" shape="280.02,500.63 276.14,495.29 274.34,496.16 273.71,496.06 273.26,495.61 272.99,494.80 272.90,493.65 259.70,493.65 259.34,495.61 258.89,496.06 258.26,496.16 257.45,495.90 256.46,495.29 252.58,500.63 257.16,503.40 261.73,505.06 266.30,505.62 270.87,505.06 275.44,503.40">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="o1" type="priority" x="0.00" y="313.04" incLanes="o0_o1_0 r1_o1_0 r1_o1_1 o2_o1_0" intLanes=":o1_0_0 :o1_1_0 :o1_2_0 :o1_3_0 :o1_4_0 :o1_5_0" shape="9.84,324.27 13.72,318.93 12.34,317.48 12.24,316.85 12.53,316.29 13.21,315.78 14.28,315.34 10.21,302.78 8.23,303.05 7.66,302.76 7.37,302.19 7.36,301.34 7.64,300.22 1.36,298.18 0.14,303.38 -0.03,308.24 0.86,312.76 2.80,316.94 5.79,320.77">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="o2" type="priority" x="101.72" y="0.00" incLanes="r2_o2_0 r2_o2_1 o3_o2_0 o1_o2_0" intLanes=":o2_0_0 :o2_1_0 :o2_2_0 :o2_3_0 :o2_4_0 :o2_5_0" shape="103.95,14.30 114.63,6.54 113.77,4.74 113.86,4.11 114.31,3.66 115.12,3.39 116.28,3.30 116.28,-3.30 110.95,-2.85 106.28,-1.51 102.25,0.73 98.88,3.87 96.16,7.90 94.08,12.82 100.36,14.86 101.31,13.11 101.88,12.82 102.50,12.92 103.20,13.41">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001010" foes="001010" cont="0"/>
    </junction>
    <junction id="o3" type="priority" x="430.88" y="0.00" incLanes="o4_o3_0 o2_o3_0 r3_o3_0 r3_o3_1" intLanes=":o3_0_0 :o3_1_0 :o3_2_0 :o3_3_0 :o3_4_0 :o3_5_0" shape="432.24,14.86 438.52,12.82 436.44,7.90 433.72,3.87 430.35,0.73 426.32,-1.51 421.65,-2.85 416.32,-3.30 416.32,3.30 418.29,3.66 418.74,4.11 418.83,4.74 418.58,5.55 417.97,6.54 428.65,14.30 430.10,12.92 430.72,12.82 431.29,13.11 431.80,13.79">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="o4" type="priority" x="532.60" y="313.04" incLanes="o3_o4_0 r4_o4_0 r4_o4_1 o0_o4_0" intLanes=":o4_0_0 :o4_1_0 :o4_2_0 :o4_3_0 :o4_4_0 :o4_5_0" shape="531.24,298.18 524.96,300.22 525.23,302.19 524.94,302.76 524.37,303.05 523.52,303.06 522.39,302.78 518.32,315.34 520.07,316.29 520.36,316.85 520.26,317.48 519.77,318.17 518.88,318.93 522.76,324.27 526.81,320.77 529.80,316.94 531.74,312.76 532.63,308.24 532.46,303.38">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="r0" type="priority" x="266.30" y="256.52" incLanes="o0_r0_0 o0_r0_1 r4_r0_0 r4_r0_1" intLanes=":r0_0_0 :r0_0_1 :r0_2_0 :r0_2_1 :r0_4_0 :r0_4_1" shape="259.70,262.96 272.90,262.96 273.31,260.80 273.83,259.93 274.54,259.20 275.47,258.61 276.60,258.17 276.24,251.28 272.20,252.80 269.03,253.71 266.30,254.01 263.57,253.71 260.40,252.80 256.36,251.28 256.00,258.17 258.06,259.20 258.77,259.93 259.29,260.80 259.60,261.81">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="r1" type="priority" x="237.77" y="235.79" incLanes="r0_r1_0 r0_r1_1 o1_r1_0 o1_r1_1" intLanes=":r1_0_0 :r1_0_1 :r1_2_0 :r1_2_1 :r1_4_0 :r1_4_1" shape="239.39,246.11 245.86,243.66 243.14,240.28 241.29,237.54 240.15,235.03 239.60,232.32 239.49,229.01 239.69,224.68 233.02,226.48 232.67,228.77 232.20,229.68 231.53,230.44 230.65,231.05 229.58,231.51 233.66,244.06 235.86,243.78 236.86,244.00 237.78,244.47 238.62,245.17">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="100000" cont="0"/>
        <request index="4" response="000100" foes="000100" cont="0"/>
        <request index="5" response="001100" foes="001100" cont="0"/>
    </junction>
    <junction id="r2" type="priority" x="248.67" y="202.25" incLanes="o2_r2_0 o2_r2_1 r1_r2_0 r1_r2_1" intLanes=":r2_0_0 :r2_0_1 :r2_2_0 :r2_2_1 :r2_4_0 :r2_4_1" shape="259.82,200.65 256.04,194.86 253.77,195.24 252.76,195.07 251.83,194.67 250.98,194.03 250.22,193.15 239.54,200.91 240.48,202.91 240.57,203.91 240.42,204.93 240.02,205.95 239.36,206.98 243.70,212.35 246.08,208.74 248.11,206.13 250.15,204.27 252.54,202.91 255.64,201.79">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="r3" type="priority" x="283.93" y="202.25" incLanes="o3_r3_0 o3_r3_1 r2_r3_0 r2_r3_1" intLanes=":r3_0_0 :r3_0_1 :r3_2_0 :r3_2_1 :r3_4_0 :r3_4_1" shape="288.90,212.35 293.24,206.98 292.18,204.93 292.03,203.91 292.12,202.91 292.47,201.90 293.06,200.91 282.38,193.15 280.77,194.67 279.84,195.07 278.83,195.24 277.73,195.17 276.56,194.86 272.78,200.65 276.96,201.79 280.06,202.91 282.45,204.27 284.49,206.13 286.52,208.74">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="r4" type="priority" x="294.83" y="235.79" incLanes="o4_r4_0 o4_r4_1 r3_r4_0 r3_r4_1" intLanes=":r4_0_0 :r4_0_1 :r4_2_0 :r4_2_1 :r4_4_0 :r4_4_1" shape="298.94,244.06 303.02,231.51 301.07,230.44 300.40,229.68 299.93,228.77 299.65,227.70 299.58,226.48 292.91,224.68 293.11,229.01 293.00,232.32 292.45,235.03 291.31,237.54 289.46,240.28 286.74,243.66 293.21,246.11 294.82,244.47 295.74,244.00 296.74,243.78 297.80,243.80">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>

    <connection from="o0_o1" to="o1_o2" fromLane="0" toLane="0" via=":o1_0_0" dir="L" state="m"/>
    <connection from="o0_o1" to="o1_r1" fromLane="0" toLane="1" via=":o1_1_0" dir="l" state="m"/>
    <connection from="o0_o4" to="o4_r4" fromLane="0" toLane="0" via=":o4_4_0" dir="r" state="M"/>
    <connection from="o0_o4" to="o4_o3" fromLane="0" toLane="0" via=":o4_5_0" dir="R" state="m"/>
    <connection from="o0_r0" to="r0_r1" fromLane="0" toLane="0" via=":r0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="o0_r0" to="r0_r1" fromLane="1" toLane="1" via=":r0_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="o1_o0" to="o0_r0" fromLane="0" toLane="0" via=":o0_4_0" dir="r" state="M"/>
    <connection from="o1_o0" to="o0_o4" fromLane="0" toLane="0" via=":o0_5_0" dir="R" state="m"/>
    <connection from="o1_o2" to="o2_o3" fromLane="0" toLane="0" via=":o2_4_0" dir="L" state="m"/>
    <connection from="o1_o2" to="o2_r2" fromLane="0" toLane="1" via=":o2_5_0" dir="l" state="m"/>
    <connection from="o1_r1" to="r1_r2" fromLane="0" toLane="0" via=":r1_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="o1_r1" to="r1_r2" fromLane="1" toLane="1" via=":r1_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="o2_o1" to="o1_r1" fromLane="0" toLane="0" via=":o1_4_0" dir="r" state="M"/>
    <connection from="o2_o1" to="o1_o0" fromLane="0" toLane="0" via=":o1_5_0" dir="R" state="m"/>
    <connection from="o2_o3" to="o3_o4" fromLane="0" toLane="0" via=":o3_2_0" dir="L" state="m"/>
    <connection from="o2_o3" to="o3_r3" fromLane="0" toLane="1" via=":o3_3_0" dir="l" state="m"/>
    <connection from="o2_r2" to="r2_r3" fromLane="0" toLane="0" via=":r2_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="o2_r2" to="r2_r3" fromLane="1" toLane="1" via=":r2_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="o3_o2" to="o2_r2" fromLane="0" toLane="0" via=":o2_2_0" dir="r" state="M"/>
    <connection from="o3_o2" to="o2_o1" fromLane="0" toLane="0" via=":o2_3_0" dir="R" state="m"/>
    <connection from="o3_o4" to="o4_o0" fromLane="0" toLane="0" via=":o4_0_0" dir="L" state="m"/>
    <connection from="o3_o4" to="o4_r4" fromLane="0" toLane="1" via=":o4_1_0" dir="l" state="m"/>
    <connection from="o3_r3" to="r3_r4" fromLane="0" toLane="0" via=":r3_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="o3_r3" to="r3_r4" fromLane="1" toLane="1" via=":r3_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="o4_o0" to="o0_o1" fromLane="0" toLane="0" via=":o0_0_0" dir="L" state="m"/>
    <connection from="o4_o0" to="o0_r0" fromLane="0" toLane="1" via=":o0_1_0" dir="l" state="m"/>
    <connection from="o4_o3" to="o3_r3" fromLane="0" toLane="0" via=":o3_0_0" dir="r" state="M"/>
    <connection from="o4_o3" to="o3_o2" fromLane="0" toLane="0" via=":o3_1_0" dir="R" state="m"/>
    <connection from="o4_r4" to="r4_r0" fromLane="0" toLane="0" via=":r4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="o4_r4" to="r4_r0" fromLane="1" toLane="1" via=":r4_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="r0_o0" to="o0_o4" fromLane="0" toLane="0" via=":o0_2_0" dir="r" state="M"/>
    <connection from="r0_o0" to="o0_o1" fromLane="1" toLane="0" via=":o0_3_0" dir="l" state="M"/>
    <connection from="r0_r1" to="r1_o1" fromLane="0" toLane="0" via=":r1_0_0" dir="r" state="M"/>
    <connection from="r0_r1" to="r1_o1" fromLane="0" toLane="1" via=":r1_0_1" dir="r" state="M"/>
    <connection from="r0_r1" to="r1_r2" fromLane="0" toLane="0" via=":r1_2_0" dir="s" state="M"/>
    <connection from="r0_r1" to="r1_r2" fromLane="1" toLane="1" via=":r1_2_1" dir="s" state="M"/>
    <connection from="r1_o1" to="o1_o0" fromLane="0" toLane="0" via=":o1_2_0" dir="r" state="M"/>
    <connection from="r1_o1" to="o1_o2" fromLane="1" toLane="0" via=":o1_3_0" dir="l" state="M"/>
    <connection from="r1_r2" to="r2_o2" fromLane="0" toLane="0" via=":r2_2_0" dir="r" state="M"/>
    <connection from="r1_r2" to="r2_o2" fromLane="0" toLane="1" via=":r2_2_1" dir="r" state="M"/>
    <connection from="r1_r2" to="r2_r3" fromLane="0" toLane="0" via=":r2_4_0" dir="s" state="M"/>
    <connection from="r1_r2" to="r2_r3" fromLane="1" toLane="1" via=":r2_4_1" dir="s" state="M"/>
    <connection from="r2_o2" to="o2_o1" fromLane="0" toLane="0" via=":o2_0_0" dir="r" state="M"/>
    <connection from="r2_o2" to="o2_o3" fromLane="1" toLane="0" via=":o2_1_0" dir="l" state="M"/>
    <connection from="r2_r3" to="r3_o3" fromLane="0" toLane="0" via=":r3_2_0" dir="r" state="M"/>
    <connection from="r2_r3" to="r3_o3" fromLane="0" toLane="1" via=":r3_2_1" dir="r" state="M"/>
    <connection from="r2_r3" to="r3_r4" fromLane="0" toLane="0" via=":r3_4_0" dir="s" state="M"/>
    <connection from="r2_r3" to="r3_r4" fromLane="1" toLane="1" via=":r3_4_1" dir="s" state="M"/>
    <connection from="r3_o3" to="o3_o2" fromLane="0" toLane="0" via=":o3_4_0" dir="r" state="M"/>
    <connection from="r3_o3" to="o3_o4" fromLane="1" toLane="0" via=":o3_5_0" dir="l" state="M"/>
    <connection from="r3_r4" to="r4_o4" fromLane="0" toLane="0" via=":r4_2_0" dir="r" state="M"/>
    <connection from="r3_r4" to="r4_o4" fromLane="0" toLane="1" via=":r4_2_1" dir="r" state="M"/>
    <connection from="r3_r4" to="r4_r0" fromLane="0" toLane="0" via=":r4_4_0" dir="s" state="M"/>
    <connection from="r3_r4" to="r4_r0" fromLane="1" toLane="1" via=":r4_4_1" dir="s" state="M"/>
    <connection from="r4_o4" to="o4_o3" fromLane="0" toLane="0" via=":o4_2_0" dir="r" state="M"/>
    <connection from="r4_o4" to="o4_o0" fromLane="1" toLane="0" via=":o4_3_0" dir="l" state="M"/>
    <connection from="r4_r0" to="r0_o0" fromLane="0" toLane="0" via=":r0_2_0" dir="r" state="M"/>
    <connection from="r4_r0" to="r0_o0" fromLane="0" toLane="1" via=":r0_2_1" dir="r" state="M"/>
    <connection from="r4_r0" to="r0_r1" fromLane="0" toLane="0" via=":r0_4_0" dir="s" state="M"/>
    <connection from="r4_r0" to="r0_r1" fromLane="1" toLane="1" via=":r0_4_1" dir="s" state="M"/>

    <connection from=":o0_0" to="o0_o1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":o0_1" to="o0_r0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":o0_2" to="o0_o4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":o0_3" to="o0_o1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":o0_4" to="o0_r0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":o0_5" to="o0_o4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":o1_0" to="o1_o2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":o1_1" to="o1_r1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":o1_2" to="o1_o0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":o1_3" to="o1_o2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":o1_4" to="o1_r1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":o1_5" to="o1_o0" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":o2_0" to="o2_o1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":o2_1" to="o2_o3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":o2_2" to="o2_r2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":o2_3" to="o2_o1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":o2_4" to="o2_o3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":o2_5" to="o2_r2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":o3_0" to="o3_r3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":o3_1" to="o3_o2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":o3_2" to="o3_o4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":o3_3" to="o3_r3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":o3_4" to="o3_o2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":o3_5" to="o3_o4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":o4_0" to="o4_o0" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":o4_1" to="o4_r4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":o4_2" to="o4_o3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":o4_3" to="o4_o0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":o4_4" to="o4_r4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":o4_5" to="o4_o3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":r0_0" to="r0_r1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r0_0" to="r0_r1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":r0_2" to="r0_o0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r0_2" to="r0_o0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":r0_4" to="r0_r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r0_4" to="r0_r1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":r1_0" to="r1_o1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r1_0" to="r1_o1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":r1_2" to="r1_r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_2" to="r1_r2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":r1_4" to="r1_r2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r1_4" to="r1_r2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":r2_0" to="r2_r3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2_0" to="r2_r3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":r2_2" to="r2_o2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2_2" to="r2_o2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":r2_4" to="r2_r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2_4" to="r2_r3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":r3_0" to="r3_r4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3_0" to="r3_r4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":r3_2" to="r3_o3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3_2" to="r3_o3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":r3_4" to="r3_r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3_4" to="r3_r4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":r4_0" to="r4_r0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r4_0" to="r4_r0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":r4_2" to="r4_o4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r4_2" to="r4_o4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":r4_4" to="r4_r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4_4" to="r4_r0" fromLane="1" toLane="1" dir="s" state="M"/>

    <roundabout nodes="r0 r1 r2 r3 r4" edges="r0_r1 r1_r2 r2_r3 r3_r4 r4_r0"/>

</net>
