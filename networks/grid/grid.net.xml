<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by networks/build.py with Eclipse SUMO netconvert 1.28.0
     inputs: grid.nod.xml grid.edg.xml ../common.typ.xml
     options: no-internal-links=false roundabouts.guess=false no-turnarounds=true junctions.corner-detail=5 tls.default-type=static lefthand=false precision=2 -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,510.00,510.00" origBoundary="0.00,0.00,510.00,510.00" projParameter="!"/>

    <type id="town1" priority="2" numLanes="1" speed="13.89" width="3.30"/>
    <type id="town2" priority="3" numLanes="2" speed="13.89" width="3.30"/>

    <edge id=":g00_0" function="internal">
        <lane id=":g00_0_0" index="0" speed="6.17" length="7.98" width="3.30" shape="-1.65,3.30 -1.34,1.13 -0.41,-0.41 1.13,-1.34 3.30,-1.65"/>
    </edge>
    <edge id=":g00_1" function="internal">
        <lane id=":g00_1_0" index="0" speed="3.96" length="2.66" width="3.30" shape="3.30,1.65 2.58,1.75 2.06,2.06 1.75,2.58 1.65,3.30"/>
    </edge>
    <edge id=":g01_0" function="internal">
        <lane id=":g01_0_0" index="0" speed="13.89" length="21.20" width="3.30" shape="-1.65,180.60 -1.65,159.40"/>
    </edge>
    <edge id=":g01_1" function="internal">
        <lane id=":g01_1_0" index="0" speed="8.76" length="17.18" width="3.30" shape="-1.65,180.60 -1.09,175.24 0.59,171.41 3.38,169.12 7.30,168.35"/>
    </edge>
    <edge id=":g01_2" function="internal">
        <lane id=":g01_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="7.30,174.95 4.83,175.30 3.06,176.36 2.00,178.13 1.65,180.60"/>
    </edge>
    <edge id=":g01_3" function="internal">
        <lane id=":g01_3_0" index="0" speed="8.76" length="17.18" width="3.30" shape="7.30,171.65 3.38,170.88 0.59,168.59 -1.09,164.76 -1.65,159.40"/>
    </edge>
    <edge id=":g01_4" function="internal">
        <lane id=":g01_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="1.65,159.40 2.00,161.87 3.06,163.64 4.83,164.70 7.30,165.05"/>
    </edge>
    <edge id=":g01_5" function="internal">
        <lane id=":g01_5_0" index="0" speed="13.89" length="21.20" width="3.30" shape="1.65,159.40 1.65,180.60"/>
    </edge>
    <edge id=":g02_0" function="internal">
        <lane id=":g02_0_0" index="0" speed="13.89" length="14.60" width="3.30" shape="-1.65,347.30 -1.65,332.70"/>
    </edge>
    <edge id=":g02_1" function="internal">
        <lane id=":g02_1_0" index="0" speed="8.07" length="4.21" width="3.30" shape="-1.65,347.30 -1.09,343.38 -0.96,343.16"/>
    </edge>
    <edge id=":g02_6" function="internal">
        <lane id=":g02_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="-0.96,343.16 0.59,340.59 3.38,338.91 7.30,338.35"/>
    </edge>
    <edge id=":g02_2" function="internal">
        <lane id=":g02_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="7.30,341.65 4.83,342.00 3.06,343.06 2.00,344.83 1.65,347.30"/>
    </edge>
    <edge id=":g02_3" function="internal">
        <lane id=":g02_3_0" index="0" speed="8.07" length="14.43" width="3.30" shape="7.30,341.65 3.38,341.09 0.59,339.41 -1.09,336.62 -1.65,332.70"/>
    </edge>
    <edge id=":g02_4" function="internal">
        <lane id=":g02_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="1.65,332.70 2.00,335.17 3.06,336.94 4.83,338.00 7.30,338.35"/>
    </edge>
    <edge id=":g02_5" function="internal">
        <lane id=":g02_5_0" index="0" speed="13.89" length="14.60" width="3.30" shape="1.65,332.70 1.65,347.30"/>
    </edge>
    <edge id=":g03_0" function="internal">
        <lane id=":g03_0_0" index="0" speed="6.17" length="7.98" width="3.30" shape="3.30,511.65 1.13,511.34 -0.41,510.41 -1.34,508.87 -1.65,506.70"/>
    </edge>
    <edge id=":g03_1" function="internal">
        <lane id=":g03_1_0" index="0" speed="3.96" length="2.66" width="3.30" shape="1.65,506.70 1.75,507.42 2.06,507.94 2.58,508.25 3.30,508.35"/>
    </edge>
    <edge id=":g10_0" function="internal">
        <lane id=":g10_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="168.35,7.30 168.00,4.83 166.94,3.06 165.17,2.00 162.70,1.65"/>
    </edge>
    <edge id=":g10_1" function="internal">
        <lane id=":g10_1_0" index="0" speed="8.07" length="14.43" width="3.30" shape="168.35,7.30 168.91,3.38 170.59,0.59 173.38,-1.09 177.30,-1.65"/>
    </edge>
    <edge id=":g10_2" function="internal">
        <lane id=":g10_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="177.30,1.65 174.83,2.00 173.06,3.06 172.00,4.83 171.65,7.30"/>
    </edge>
    <edge id=":g10_3" function="internal">
        <lane id=":g10_3_0" index="0" speed="13.89" length="14.60" width="3.30" shape="177.30,1.65 162.70,1.65"/>
    </edge>
    <edge id=":g10_4" function="internal">
        <lane id=":g10_4_0" index="0" speed="13.89" length="14.60" width="3.30" shape="162.70,-1.65 177.30,-1.65"/>
    </edge>
    <edge id=":g10_5" function="internal">
        <lane id=":g10_5_0" index="0" speed="8.07" length="4.21" width="3.30" shape="162.70,-1.65 166.62,-1.09 166.84,-0.96"/>
    </edge>
    <edge id=":g10_6" function="internal">
        <lane id=":g10_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="166.84,-0.96 169.41,0.59 171.09,3.38 171.65,7.30"/>
    </edge>
    <edge id=":g11_0" function="internal">
        <lane id=":g11_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="168.35,180.60 168.00,178.13 166.94,176.36 165.17,175.30 162.70,174.95"/>
    </edge>
    <edge id=":g11_1" function="internal">
        <lane id=":g11_1_0" index="0" speed="13.89" length="21.20" width="3.30" shape="168.35,180.60 168.35,159.40"/>
    </edge>
    <edge id=":g11_2" function="internal">
        <lane id=":g11_2_0" index="0" speed="8.76" length="5.77" width="3.30" shape="168.35,180.60 168.91,175.24 169.06,174.89"/>
    </edge>
    <edge id=":g11_14" function="internal">
        <lane id=":g11_14_0" index="0" speed="8.76" length="11.41" width="3.30" shape="169.06,174.89 170.59,171.41 173.38,169.12 177.30,168.35"/>
    </edge>
    <edge id=":g11_3" function="internal">
        <lane id=":g11_3_0" index="0" speed="6.54" length="9.11" width="3.30" shape="177.30,174.95 174.83,175.30 173.06,176.36 172.00,178.13 171.65,180.60"/>
    </edge>
    <edge id=":g11_4" function="internal">
        <lane id=":g11_4_0" index="0" speed="13.89" length="14.60" width="3.30" shape="177.30,174.95 162.70,174.95"/>
        <lane id=":g11_4_1" index="1" speed="13.89" length="14.60" width="3.30" shape="177.30,171.65 162.70,171.65"/>
    </edge>
    <edge id=":g11_6" function="internal">
        <lane id=":g11_6_0" index="0" speed="8.76" length="3.83" width="3.30" shape="177.30,171.65 173.54,170.91"/>
    </edge>
    <edge id=":g11_15" function="internal">
        <lane id=":g11_15_0" index="0" speed="8.76" length="13.34" width="3.30" shape="173.54,170.91 173.38,170.88 170.59,168.59 168.91,164.76 168.35,159.40"/>
    </edge>
    <edge id=":g11_7" function="internal">
        <lane id=":g11_7_0" index="0" speed="6.54" length="9.11" width="3.30" shape="171.65,159.40 172.00,161.87 173.06,163.64 174.83,164.70 177.30,165.05"/>
    </edge>
    <edge id=":g11_8" function="internal">
        <lane id=":g11_8_0" index="0" speed="13.89" length="21.20" width="3.30" shape="171.65,159.40 171.65,180.60"/>
    </edge>
    <edge id=":g11_9" function="internal">
        <lane id=":g11_9_0" index="0" speed="8.76" length="5.77" width="3.30" shape="171.65,159.40 171.09,164.76 170.94,165.11"/>
    </edge>
    <edge id=":g11_16" function="internal">
        <lane id=":g11_16_0" index="0" speed="8.76" length="11.41" width="3.30" shape="170.94,165.11 169.41,168.59 166.62,170.88 162.70,171.65"/>
    </edge>
    <edge id=":g11_10" function="internal">
        <lane id=":g11_10_0" index="0" speed="6.54" length="9.11" width="3.30" shape="162.70,165.05 165.17,164.70 166.94,163.64 168.00,161.87 168.35,159.40"/>
    </edge>
    <edge id=":g11_11" function="internal">
        <lane id=":g11_11_0" index="0" speed="13.89" length="14.60" width="3.30" shape="162.70,165.05 177.30,165.05"/>
        <lane id=":g11_11_1" index="1" speed="13.89" length="14.60" width="3.30" shape="162.70,168.35 177.30,168.35"/>
    </edge>
    <edge id=":g11_13" function="internal">
        <lane id=":g11_13_0" index="0" speed="8.76" length="3.83" width="3.30" shape="162.70,168.35 166.46,169.09"/>
    </edge>
    <edge id=":g11_17" function="internal">
        <lane id=":g11_17_0" index="0" speed="8.76" length="13.34" width="3.30" shape="166.46,169.09 166.62,169.12 169.41,171.41 171.09,175.24 171.65,180.60"/>
    </edge>
    <edge id=":g12_0" function="internal">
        <lane id=":g12_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="168.35,347.30 168.00,344.83 166.94,343.06 165.17,342.00 162.70,341.65"/>
    </edge>
    <edge id=":g12_1" function="internal">
        <lane id=":g12_1_0" index="0" speed="13.89" length="14.60" width="3.30" shape="168.35,347.30 168.35,332.70"/>
    </edge>
    <edge id=":g12_2" function="internal">
        <lane id=":g12_2_0" index="0" speed="7.87" length="4.21" width="3.30" shape="168.35,347.30 169.16,344.12 169.70,343.37"/>
    </edge>
    <edge id=":g12_12" function="internal">
        <lane id=":g12_12_0" index="0" speed="7.87" length="9.46" width="3.30" shape="169.70,343.37 171.24,341.24 174.12,339.16 177.30,338.35"/>
    </edge>
    <edge id=":g12_3" function="internal">
        <lane id=":g12_3_0" index="0" speed="6.54" length="9.11" width="3.30" shape="177.30,341.65 174.83,342.00 173.06,343.06 172.00,344.83 171.65,347.30"/>
    </edge>
    <edge id=":g12_4" function="internal">
        <lane id=":g12_4_0" index="0" speed="13.89" length="14.60" width="3.30" shape="177.30,341.65 162.70,341.65"/>
    </edge>
    <edge id=":g12_5" function="internal">
        <lane id=":g12_5_0" index="0" speed="7.87" length="4.21" width="3.30" shape="177.30,341.65 174.12,340.84 173.37,340.30"/>
    </edge>
    <edge id=":g12_13" function="internal">
        <lane id=":g12_13_0" index="0" speed="7.87" length="9.46" width="3.30" shape="173.37,340.30 171.24,338.76 169.16,335.88 168.35,332.70"/>
    </edge>
    <edge id=":g12_6" function="internal">
        <lane id=":g12_6_0" index="0" speed="6.54" length="9.11" width="3.30" shape="171.65,332.70 172.00,335.17 173.06,336.94 174.83,338.00 177.30,338.35"/>
    </edge>
    <edge id=":g12_7" function="internal">
        <lane id=":g12_7_0" index="0" speed="13.89" length="14.60" width="3.30" shape="171.65,332.70 171.65,347.30"/>
    </edge>
    <edge id=":g12_8" function="internal">
        <lane id=":g12_8_0" index="0" speed="7.87" length="4.21" width="3.30" shape="171.65,332.70 170.84,335.88 170.30,336.63"/>
    </edge>
    <edge id=":g12_14" function="internal">
        <lane id=":g12_14_0" index="0" speed="7.87" length="9.46" width="3.30" shape="170.30,336.63 168.76,338.76 165.88,340.84 162.70,341.65"/>
    </edge>
    <edge id=":g12_9" function="internal">
        <lane id=":g12_9_0" index="0" speed="6.54" length="9.11" width="3.30" shape="162.70,338.35 165.17,338.00 166.94,336.94 168.00,335.17 168.35,332.70"/>
    </edge>
    <edge id=":g12_10" function="internal">
        <lane id=":g12_10_0" index="0" speed="13.89" length="14.60" width="3.30" shape="162.70,338.35 177.30,338.35"/>
    </edge>
    <edge id=":g12_11" function="internal">
        <lane id=":g12_11_0" index="0" speed="7.87" length="4.21" width="3.30" shape="162.70,338.35 165.88,339.16 166.63,339.70"/>
    </edge>
    <edge id=":g12_15" function="internal">
        <lane id=":g12_15_0" index="0" speed="7.87" length="9.46" width="3.30" shape="166.63,339.70 168.76,341.24 170.84,344.12 171.65,347.30"/>
    </edge>
    <edge id=":g13_0" function="internal">
        <lane id=":g13_0_0" index="0" speed="13.89" length="14.60" width="3.30" shape="177.30,511.65 162.70,511.65"/>
    </edge>
    <edge id=":g13_1" function="internal">
        <lane id=":g13_1_0" index="0" speed="8.07" length="4.21" width="3.30" shape="177.30,511.65 173.38,511.09 173.16,510.96"/>
    </edge>
    <edge id=":g13_6" function="internal">
        <lane id=":g13_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="173.16,510.96 170.59,509.41 168.91,506.62 168.35,502.70"/>
    </edge>
    <edge id=":g13_2" function="internal">
        <lane id=":g13_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="171.65,502.70 172.00,505.17 173.06,506.94 174.83,508.00 177.30,508.35"/>
    </edge>
    <edge id=":g13_3" function="internal">
        <lane id=":g13_3_0" index="0" speed="8.07" length="14.43" width="3.30" shape="171.65,502.70 171.09,506.62 169.41,509.41 166.62,511.09 162.70,511.65"/>
    </edge>
    <edge id=":g13_4" function="internal">
        <lane id=":g13_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="162.70,508.35 165.17,508.00 166.94,506.94 168.00,505.17 168.35,502.70"/>
    </edge>
    <edge id=":g13_5" function="internal">
        <lane id=":g13_5_0" index="0" speed="13.89" length="14.60" width="3.30" shape="162.70,508.35 177.30,508.35"/>
    </edge>
    <edge id=":g20_0" function="internal">
        <lane id=":g20_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="335.05,7.30 334.70,4.83 333.64,3.06 331.87,2.00 329.40,1.65"/>
    </edge>
    <edge id=":g20_1" function="internal">
        <lane id=":g20_1_0" index="0" speed="8.76" length="17.18" width="3.30" shape="338.35,7.30 339.12,3.38 341.41,0.59 345.24,-1.09 350.60,-1.65"/>
    </edge>
    <edge id=":g20_2" function="internal">
        <lane id=":g20_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="350.60,1.65 348.13,2.00 346.36,3.06 345.30,4.83 344.95,7.30"/>
    </edge>
    <edge id=":g20_3" function="internal">
        <lane id=":g20_3_0" index="0" speed="13.89" length="21.20" width="3.30" shape="350.60,1.65 329.40,1.65"/>
    </edge>
    <edge id=":g20_4" function="internal">
        <lane id=":g20_4_0" index="0" speed="13.89" length="21.20" width="3.30" shape="329.40,-1.65 350.60,-1.65"/>
    </edge>
    <edge id=":g20_5" function="internal">
        <lane id=":g20_5_0" index="0" speed="8.76" length="17.18" width="3.30" shape="329.40,-1.65 334.76,-1.09 338.59,0.59 340.88,3.38 341.65,7.30"/>
    </edge>
    <edge id=":g21_0" function="internal">
        <lane id=":g21_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="335.05,180.60 334.70,178.13 333.64,176.36 331.87,175.30 329.40,174.95"/>
    </edge>
    <edge id=":g21_1" function="internal">
        <lane id=":g21_1_0" index="0" speed="13.89" length="21.20" width="3.30" shape="335.05,180.60 335.05,159.40"/>
        <lane id=":g21_1_1" index="1" speed="13.89" length="21.20" width="3.30" shape="338.35,180.60 338.35,159.40"/>
    </edge>
    <edge id=":g21_3" function="internal">
        <lane id=":g21_3_0" index="0" speed="9.36" length="5.27" width="3.30" shape="338.35,180.60 339.10,175.38"/>
    </edge>
    <edge id=":g21_16" function="internal">
        <lane id=":g21_16_0" index="0" speed="9.36" length="14.49" width="3.30" shape="339.10,175.38 339.12,175.24 341.41,171.41 345.24,169.12 350.60,168.35"/>
    </edge>
    <edge id=":g21_4" function="internal">
        <lane id=":g21_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="350.60,174.95 348.13,175.30 346.36,176.36 345.30,178.13 344.95,180.60"/>
    </edge>
    <edge id=":g21_5" function="internal">
        <lane id=":g21_5_0" index="0" speed="13.89" length="21.20" width="3.30" shape="350.60,174.95 329.40,174.95"/>
        <lane id=":g21_5_1" index="1" speed="13.89" length="21.20" width="3.30" shape="350.60,171.65 329.40,171.65"/>
    </edge>
    <edge id=":g21_7" function="internal">
        <lane id=":g21_7_0" index="0" speed="9.36" length="5.27" width="3.30" shape="350.60,171.65 345.38,170.90"/>
    </edge>
    <edge id=":g21_17" function="internal">
        <lane id=":g21_17_0" index="0" speed="9.36" length="14.49" width="3.30" shape="345.38,170.90 345.24,170.88 341.41,168.59 339.12,164.76 338.35,159.40"/>
    </edge>
    <edge id=":g21_8" function="internal">
        <lane id=":g21_8_0" index="0" speed="6.54" length="9.11" width="3.30" shape="344.95,159.40 345.30,161.87 346.36,163.64 348.13,164.70 350.60,165.05"/>
    </edge>
    <edge id=":g21_9" function="internal">
        <lane id=":g21_9_0" index="0" speed="13.89" length="21.20" width="3.30" shape="344.95,159.40 344.95,180.60"/>
        <lane id=":g21_9_1" index="1" speed="13.89" length="21.20" width="3.30" shape="341.65,159.40 341.65,180.60"/>
    </edge>
    <edge id=":g21_11" function="internal">
        <lane id=":g21_11_0" index="0" speed="9.36" length="5.27" width="3.30" shape="341.65,159.40 340.90,164.62"/>
    </edge>
    <edge id=":g21_18" function="internal">
        <lane id=":g21_18_0" index="0" speed="9.36" length="14.49" width="3.30" shape="340.90,164.62 340.88,164.76 338.59,168.59 334.76,170.88 329.40,171.65"/>
    </edge>
    <edge id=":g21_12" function="internal">
        <lane id=":g21_12_0" index="0" speed="6.54" length="9.11" width="3.30" shape="329.40,165.05 331.87,164.70 333.64,163.64 334.70,161.87 335.05,159.40"/>
    </edge>
    <edge id=":g21_13" function="internal">
        <lane id=":g21_13_0" index="0" speed="13.89" length="21.20" width="3.30" shape="329.40,165.05 350.60,165.05"/>
        <lane id=":g21_13_1" index="1" speed="13.89" length="21.20" width="3.30" shape="329.40,168.35 350.60,168.35"/>
    </edge>
    <edge id=":g21_15" function="internal">
        <lane id=":g21_15_0" index="0" speed="9.36" length="5.27" width="3.30" shape="329.40,168.35 334.62,169.10"/>
    </edge>
    <edge id=":g21_19" function="internal">
        <lane id=":g21_19_0" index="0" speed="9.36" length="14.49" width="3.30" shape="334.62,169.10 334.76,169.12 338.59,171.41 340.88,175.24 341.65,180.60"/>
    </edge>
    <edge id=":g22_0" function="internal">
        <lane id=":g22_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="335.05,347.30 334.70,344.83 333.64,343.06 331.87,342.00 329.40,341.65"/>
    </edge>
    <edge id=":g22_1" function="internal">
        <lane id=":g22_1_0" index="0" speed="13.89" length="14.60" width="3.30" shape="335.05,347.30 335.05,332.70"/>
        <lane id=":g22_1_1" index="1" speed="13.89" length="14.60" width="3.30" shape="338.35,347.30 338.35,332.70"/>
    </edge>
    <edge id=":g22_3" function="internal">
        <lane id=":g22_3_0" index="0" speed="8.76" length="3.83" width="3.30" shape="338.35,347.30 339.09,343.54"/>
    </edge>
    <edge id=":g22_14" function="internal">
        <lane id=":g22_14_0" index="0" speed="8.76" length="13.34" width="3.30" shape="339.09,343.54 339.12,343.38 341.41,340.59 345.24,338.91 350.60,338.35"/>
    </edge>
    <edge id=":g22_4" function="internal">
        <lane id=":g22_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="350.60,341.65 348.13,342.00 346.36,343.06 345.30,344.83 344.95,347.30"/>
    </edge>
    <edge id=":g22_5" function="internal">
        <lane id=":g22_5_0" index="0" speed="13.89" length="21.20" width="3.30" shape="350.60,341.65 329.40,341.65"/>
    </edge>
    <edge id=":g22_6" function="internal">
        <lane id=":g22_6_0" index="0" speed="8.76" length="5.77" width="3.30" shape="350.60,341.65 345.24,341.09 344.89,340.94"/>
    </edge>
    <edge id=":g22_15" function="internal">
        <lane id=":g22_15_0" index="0" speed="8.76" length="11.41" width="3.30" shape="344.89,340.94 341.41,339.41 339.12,336.62 338.35,332.70"/>
    </edge>
    <edge id=":g22_7" function="internal">
        <lane id=":g22_7_0" index="0" speed="6.54" length="9.11" width="3.30" shape="344.95,332.70 345.30,335.17 346.36,336.94 348.13,338.00 350.60,338.35"/>
    </edge>
    <edge id=":g22_8" function="internal">
        <lane id=":g22_8_0" index="0" speed="13.89" length="14.60" width="3.30" shape="344.95,332.70 344.95,347.30"/>
        <lane id=":g22_8_1" index="1" speed="13.89" length="14.60" width="3.30" shape="341.65,332.70 341.65,347.30"/>
    </edge>
    <edge id=":g22_10" function="internal">
        <lane id=":g22_10_0" index="0" speed="8.76" length="3.83" width="3.30" shape="341.65,332.70 340.91,336.46"/>
    </edge>
    <edge id=":g22_16" function="internal">
        <lane id=":g22_16_0" index="0" speed="8.76" length="13.34" width="3.30" shape="340.91,336.46 340.88,336.62 338.59,339.41 334.76,341.09 329.40,341.65"/>
    </edge>
    <edge id=":g22_11" function="internal">
        <lane id=":g22_11_0" index="0" speed="6.54" length="9.11" width="3.30" shape="329.40,338.35 331.87,338.00 333.64,336.94 334.70,335.17 335.05,332.70"/>
    </edge>
    <edge id=":g22_12" function="internal">
        <lane id=":g22_12_0" index="0" speed="13.89" length="21.20" width="3.30" shape="329.40,338.35 350.60,338.35"/>
    </edge>
    <edge id=":g22_13" function="internal">
        <lane id=":g22_13_0" index="0" speed="8.76" length="5.77" width="3.30" shape="329.40,338.35 334.76,338.91 335.11,339.06"/>
    </edge>
    <edge id=":g22_17" function="internal">
        <lane id=":g22_17_0" index="0" speed="8.76" length="11.41" width="3.30" shape="335.11,339.06 338.59,340.59 340.88,343.38 341.65,347.30"/>
    </edge>
    <edge id=":g23_0" function="internal">
        <lane id=":g23_0_0" index="0" speed="13.89" length="21.20" width="3.30" shape="350.60,511.65 329.40,511.65"/>
    </edge>
    <edge id=":g23_1" function="internal">
        <lane id=":g23_1_0" index="0" speed="8.76" length="17.18" width="3.30" shape="350.60,511.65 345.24,511.09 341.41,509.41 339.12,506.62 338.35,502.70"/>
    </edge>
    <edge id=":g23_2" function="internal">
        <lane id=":g23_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="344.95,502.70 345.30,505.17 346.36,506.94 348.13,508.00 350.60,508.35"/>
    </edge>
    <edge id=":g23_3" function="internal">
        <lane id=":g23_3_0" index="0" speed="8.76" length="17.18" width="3.30" shape="341.65,502.70 340.88,506.62 338.59,509.41 334.76,511.09 329.40,511.65"/>
    </edge>
    <edge id=":g23_4" function="internal">
        <lane id=":g23_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="329.40,508.35 331.87,508.00 333.64,506.94 334.70,505.17 335.05,502.70"/>
    </edge>
    <edge id=":g23_5" function="internal">
        <lane id=":g23_5_0" index="0" speed="13.89" length="21.20" width="3.30" shape="329.40,508.35 350.60,508.35"/>
    </edge>
    <edge id=":g30_0" function="internal">
        <lane id=":g30_0_0" index="0" speed="3.96" length="2.66" width="3.30" shape="508.35,3.30 508.25,2.58 507.94,2.06 507.42,1.75 506.70,1.65"/>
    </edge>
    <edge id=":g30_1" function="internal">
        <lane id=":g30_1_0" index="0" speed="6.17" length="7.98" width="3.30" shape="506.70,-1.65 508.87,-1.34 510.41,-0.41 511.34,1.13 511.65,3.30"/>
    </edge>
    <edge id=":g31_0" function="internal">
        <lane id=":g31_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="508.35,180.60 508.00,178.13 506.94,176.36 505.17,175.30 502.70,174.95"/>
    </edge>
    <edge id=":g31_1" function="internal">
        <lane id=":g31_1_0" index="0" speed="13.89" length="21.20" width="3.30" shape="508.35,180.60 508.35,159.40"/>
    </edge>
    <edge id=":g31_2" function="internal">
        <lane id=":g31_2_0" index="0" speed="13.89" length="21.20" width="3.30" shape="511.65,159.40 511.65,180.60"/>
    </edge>
    <edge id=":g31_3" function="internal">
        <lane id=":g31_3_0" index="0" speed="8.76" length="17.18" width="3.30" shape="511.65,159.40 511.09,164.76 509.41,168.59 506.62,170.88 502.70,171.65"/>
    </edge>
    <edge id=":g31_4" function="internal">
        <lane id=":g31_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="502.70,165.05 505.17,164.70 506.94,163.64 508.00,161.87 508.35,159.40"/>
    </edge>
    <edge id=":g31_5" function="internal">
        <lane id=":g31_5_0" index="0" speed="8.76" length="17.18" width="3.30" shape="502.70,168.35 506.62,169.12 509.41,171.41 511.09,175.24 511.65,180.60"/>
    </edge>
    <edge id=":g32_0" function="internal">
        <lane id=":g32_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="508.35,347.30 508.00,344.83 506.94,343.06 505.17,342.00 502.70,341.65"/>
    </edge>
    <edge id=":g32_1" function="internal">
        <lane id=":g32_1_0" index="0" speed="13.89" length="14.60" width="3.30" shape="508.35,347.30 508.35,332.70"/>
    </edge>
    <edge id=":g32_2" function="internal">
        <lane id=":g32_2_0" index="0" speed="13.89" length="14.60" width="3.30" shape="511.65,332.70 511.65,347.30"/>
    </edge>
    <edge id=":g32_3" function="internal">
        <lane id=":g32_3_0" index="0" speed="8.07" length="4.21" width="3.30" shape="511.65,332.70 511.09,336.62 510.96,336.84"/>
    </edge>
    <edge id=":g32_6" function="internal">
        <lane id=":g32_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="510.96,336.84 509.41,339.41 506.62,341.09 502.70,341.65"/>
    </edge>
    <edge id=":g32_4" function="internal">
        <lane id=":g32_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="502.70,338.35 505.17,338.00 506.94,336.94 508.00,335.17 508.35,332.70"/>
    </edge>
    <edge id=":g32_5" function="internal">
        <lane id=":g32_5_0" index="0" speed="8.07" length="14.43" width="3.30" shape="502.70,338.35 506.62,338.91 509.41,340.59 511.09,343.38 511.65,347.30"/>
    </edge>
    <edge id=":g33_0" function="internal">
        <lane id=":g33_0_0" index="0" speed="6.17" length="7.98" width="3.30" shape="511.65,506.70 511.34,508.87 510.41,510.41 508.87,511.34 506.70,511.65"/>
    </edge>
    <edge id=":g33_1" function="internal">
        <lane id=":g33_1_0" index="0" speed="3.96" length="2.66" width="3.30" shape="506.70,508.35 507.42,508.25 507.94,507.94 508.25,507.42 508.35,506.70"/>
    </edge>

    <edge id="g00_g01" from="g00" to="g01" priority="2" type="town1">
        <lane id="g00_g01_0" index="0" speed="13.89" length="156.10" width="3.30" shape="1.65,3.30 1.65,159.40"/>
    </edge>
    <edge id="g00_g10" from="g00" to="g10" priority="2" type="town1">
        <lane id="g00_g10_0" index="0" speed="13.89" length="159.40" width="3.30" shape="3.30,-1.65 162.70,-1.65"/>
    </edge>
    <edge id="g01_g00" from="g01" to="g00" priority="2" type="town1">
        <lane id="g01_g00_0" index="0" speed="13.89" length="156.10" width="3.30" shape="-1.65,159.40 -1.65,3.30"/>
    </edge>
    <edge id="g01_g02" from="g01" to="g02" priority="2" type="town1">
        <lane id="g01_g02_0" index="0" speed="13.89" length="152.10" width="3.30" shape="1.65,180.60 1.65,332.70"/>
    </edge>
    <edge id="g01_g11" from="g01" to="g11" priority="3" type="town2">
        <lane id="g01_g11_0" index="0" speed="13.89" length="155.40" width="3.30" shape="7.30,165.05 162.70,165.05"/>
        <lane id="g01_g11_1" index="1" speed="13.89" length="155.40" width="3.30" shape="7.30,168.35 162.70,168.35"/>
    </edge>
    <edge id="g02_g01" from="g02" to="g01" priority="2" type="town1">
        <lane id="g02_g01_0" index="0" speed="13.89" length="152.10" width="3.30" shape="-1.65,332.70 -1.65,180.60"/>
    </edge>
    <edge id="g02_g03" from="g02" to="g03" priority="2" type="town1">
        <lane id="g02_g03_0" index="0" speed="13.89" length="159.40" width="3.30" shape="1.65,347.30 1.65,506.70"/>
    </edge>
    <edge id="g02_g12" from="g02" to="g12" priority="2" type="town1">
        <lane id="g02_g12_0" index="0" speed="13.89" length="155.40" width="3.30" shape="7.30,338.35 162.70,338.35"/>
    </edge>
    <edge id="g03_g02" from="g03" to="g02" priority="2" type="town1">
        <lane id="g03_g02_0" index="0" speed="13.89" length="159.40" width="3.30" shape="-1.65,506.70 -1.65,347.30"/>
    </edge>
    <edge id="g03_g13" from="g03" to="g13" priority="2" type="town1">
        <lane id="g03_g13_0" index="0" speed="13.89" length="159.40" width="3.30" shape="3.30,508.35 162.70,508.35"/>
    </edge>
    <edge id="g10_g00" from="g10" to="g00" priority="2" type="town1">
        <lane id="g10_g00_0" index="0" speed="13.89" length="159.40" width="3.30" shape="162.70,1.65 3.30,1.65"/>
    </edge>
    <edge id="g10_g11" from="g10" to="g11" priority="2" type="town1">
        <lane id="g10_g11_0" index="0" speed="13.89" length="152.10" width="3.30" shape="171.65,7.30 171.65,159.40"/>
    </edge>
    <edge id="g10_g20" from="g10" to="g20" priority="2" type="town1">
        <lane id="g10_g20_0" index="0" speed="13.89" length="152.10" width="3.30" shape="177.30,-1.65 329.40,-1.65"/>
    </edge>
    <edge id="g11_g01" from="g11" to="g01" priority="3" type="town2">
        <lane id="g11_g01_0" index="0" speed="13.89" length="155.40" width="3.30" shape="162.70,174.95 7.30,174.95"/>
        <lane id="g11_g01_1" index="1" speed="13.89" length="155.40" width="3.30" shape="162.70,171.65 7.30,171.65"/>
    </edge>
    <edge id="g11_g10" from="g11" to="g10" priority="2" type="town1">
        <lane id="g11_g10_0" index="0" speed="13.89" length="152.10" width="3.30" shape="168.35,159.40 168.35,7.30"/>
    </edge>
    <edge id="g11_g12" from="g11" to="g12" priority="2" type="town1">
        <lane id="g11_g12_0" index="0" speed="13.89" length="152.10" width="3.30" shape="171.65,180.60 171.65,332.70"/>
    </edge>
    <edge id="g11_g21" from="g11" to="g21" priority="3" type="town2">
        <lane id="g11_g21_0" index="0" speed="13.89" length="152.10" width="3.30" shape="177.30,165.05 329.40,165.05"/>
        <lane id="g11_g21_1" index="1" speed="13.89" length="152.10" width="3.30" shape="177.30,168.35 329.40,168.35"/>
    </edge>
    <edge id="g12_g02" from="g12" to="g02" priority="2" type="town1">
        <lane id="g12_g02_0" index="0" speed="13.89" length="155.40" width="3.30" shape="162.70,341.65 7.30,341.65"/>
    </edge>
    <edge id="g12_g11" from="g12" to="g11" priority="2" type="town1">
        <lane id="g12_g11_0" index="0" speed="13.89" length="152.10" width="3.30" shape="168.35,332.70 168.35,180.60"/>
    </edge>
    <edge id="g12_g13" from="g12" to="g13" priority="2" type="town1">
        <lane id="g12_g13_0" index="0" speed="13.89" length="155.40" width="3.30" shape="171.65,347.30 171.65,502.70"/>
    </edge>
    <edge id="g12_g22" from="g12" to="g22" priority="2" type="town1">
        <lane id="g12_g22_0" index="0" speed="13.89" length="152.10" width="3.30" shape="177.30,338.35 329.40,338.35"/>
    </edge>
    <edge id="g13_g03" from="g13" to="g03" priority="2" type="town1">
        <lane id="g13_g03_0" index="0" speed="13.89" length="159.40" width="3.30" shape="162.70,511.65 3.30,511.65"/>
    </edge>
    <edge id="g13_g12" from="g13" to="g12" priority="2" type="town1">
        <lane id="g13_g12_0" index="0" speed="13.89" length="155.40" width="3.30" shape="168.35,502.70 168.35,347.30"/>
    </edge>
    <edge id="g13_g23" from="g13" to="g23" priority="2" type="town1">
        <lane id="g13_g23_0" index="0" speed="13.89" length="152.10" width="3.30" shape="177.30,508.35 329.40,508.35"/>
    </edge>
    <edge id="g20_g10" from="g20" to="g10" priority="2" type="town1">
        <lane id="g20_g10_0" index="0" speed="13.89" length="152.10" width="3.30" shape="329.40,1.65 177.30,1.65"/>
    </edge>
    <edge id="g20_g21" from="g20" to="g21" priority="3" type="town2">
        <lane id="g20_g21_0" index="0" speed="13.89" length="152.10" width="3.30" shape="344.95,7.30 344.95,159.40"/>
        <lane id="g20_g21_1" index="1" speed="13.89" length="152.10" width="3.30" shape="341.65,7.30 341.65,159.40"/>
    </edge>
    <edge id="g20_g30" from="g20" to="g30" priority="2" type="town1">
        <lane id="g20_g30_0" index="0" speed="13.89" length="156.10" width="3.30" shape="350.60,-1.65 506.70,-1.65"/>
    </edge>
    <edge id="g21_g11" from="g21" to="g11" priority="3" type="town2">
        <lane id="g21_g11_0" index="0" speed="13.89" length="152.10" width="3.30" shape="329.40,174.95 177.30,174.95"/>
        <lane id="g21_g11_1" index="1" speed="13.89" length="152.10" width="3.30" shape="329.40,171.65 177.30,171.65"/>
    </edge>
    <edge id="g21_g20" from="g21" to="g20" priority="3" type="town2">
        <lane id="g21_g20_0" index="0" speed="13.89" length="152.10" width="3.30" shape="335.05,159.40 335.05,7.30"/>
        <lane id="g21_g20_1" index="1" speed="13.89" length="152.10" width="3.30" shape="338.35,159.40 338.35,7.30"/>
    </edge>
    <edge id="g21_g22" from="g21" to="g22" priority="3" type="town2">
        <lane id="g21_g22_0" index="0" speed="13.89" length="152.10" width="3.30" shape="344.95,180.60 344.95,332.70"/>
        <lane id="g21_g22_1" index="1" speed="13.89" length="152.10" width="3.30" shape="341.65,180.60 341.65,332.70"/>
    </edge>
    <edge id="g21_g31" from="g21" to="g31" priority="3" type="town2">
        <lane id="g21_g31_0" index="0" speed="13.89" length="152.10" width="3.30" shape="350.60,165.05 502.70,165.05"/>
        <lane id="g21_g31_1" index="1" speed="13.89" length="152.10" width="3.30" shape="350.60,168.35 502.70,168.35"/>
    </edge>
    <edge id="g22_g12" from="g22" to="g12" priority="2" type="town1">
        <lane id="g22_g12_0" index="0" speed="13.89" length="152.10" width="3.30" shape="329.40,341.65 177.30,341.65"/>
    </edge>
    <edge id="g22_g21" from="g22" to="g21" priority="3" type="town2">
        <lane id="g22_g21_0" index="0" speed="13.89" length="152.10" width="3.30" shape="335.05,332.70 335.05,180.60"/>
        <lane id="g22_g21_1" index="1" speed="13.89" length="152.10" width="3.30" shape="338.35,332.70 338.35,180.60"/>
    </edge>
    <edge id="g22_g23" from="g22" to="g23" priority="3" type="town2">
        <lane id="g22_g23_0" index="0" speed="13.89" length="155.40" width="3.30" shape="344.95,347.30 344.95,502.70"/>
        <lane id="g22_g23_1" index="1" speed="13.89" length="155.40" width="3.30" shape="341.65,347.30 341.65,502.70"/>
    </edge>
    <edge id="g22_g32" from="g22" to="g32" priority="2" type="town1">
        <lane id="g22_g32_0" index="0" speed="13.89" length="152.10" width="3.30" shape="350.60,338.35 502.70,338.35"/>
    </edge>
    <edge id="g23_g13" from="g23" to="g13" priority="2" type="town1">
        <lane id="g23_g13_0" index="0" speed="13.89" length="152.10" width="3.30" shape="329.40,511.65 177.30,511.65"/>
    </edge>
    <edge id="g23_g22" from="g23" to="g22" priority="3" type="town2">
        <lane id="g23_g22_0" index="0" speed="13.89" length="155.40" width="3.30" shape="335.05,502.70 335.05,347.30"/>
        <lane id="g23_g22_1" index="1" speed="13.89" length="155.40" width="3.30" shape="338.35,502.70 338.35,347.30"/>
    </edge>
    <edge id="g23_g33" from="g23" to="g33" priority="2" type="town1">
        <lane id="g23_g33_0" index="0" speed="13.89" length="156.10" width="3.30" shape="350.60,508.35 506.70,508.35"/>
    </edge>
    <edge id="g30_g20" from="g30" to="g20" priority="2" type="town1">
        <lane id="g30_g20_0" index="0" speed="13.89" length="156.10" width="3.30" shape="506.70,1.65 350.60,1.65"/>
    </edge>
    <edge id="g30_g31" from="g30" to="g31" priority="2" type="town1">
        <lane id="g30_g31_0" index="0" speed="13.89" length="156.10" width="3.30" shape="511.65,3.30 511.65,159.40"/>
    </edge>
    <edge id="g31_g21" from="g31" to="g21" priority="3" type="town2">
        <lane id="g31_g21_0" index="0" speed="13.89" length="152.10" width="3.30" shape="502.70,174.95 350.60,174.95"/>
        <lane id="g31_g21_1" index="1" speed="13.89" length="152.10" width="3.30" shape="502.70,171.65 350.60,171.65"/>
    </edge>
    <edge id="g31_g30" from="g31" to="g30" priority="2" type="town1">
        <lane id="g31_g30_0" index="0" speed="13.89" length="156.10" width="3.30" shape="508.35,159.40 508.35,3.30"/>
    </edge>
    <edge id="g31_g32" from="g31" to="g32" priority="2" type="town1">
        <lane id="g31_g32_0" index="0" speed="13.89" length="152.10" width="3.30" shape="511.65,180.60 511.65,332.70"/>
    </edge>
    <edge id="g32_g22" from="g32" to="g22" priority="2" type="town1">
        <lane id="g32_g22_0" index="0" speed="13.89" length="152.10" width="3.30" shape="502.70,341.65 350.60,341.65"/>
    </edge>
    <edge id="g32_g31" from="g32" to="g31" priority="2" type="town1">
        <lane id="g32_g31_0" index="0" speed="13.89" length="152.10" width="3.30" shape="508.35,332.70 508.35,180.60"/>
    </edge>
    <edge id="g32_g33" from="g32" to="g33" priority="2" type="town1">
        <lane id="g32_g33_0" index="0" speed="13.89" length="159.40" width="3.30" shape="511.65,347.30 511.65,506.70"/>
    </edge>
    <edge id="g33_g23" from="g33" to="g23" priority="2" type="town1">
        <lane id="g33_g23_0" index="0" speed="13.89" length="156.10" width="3.30" shape="506.70,511.65 350.60,511.65"/>
    </edge>
    <edge id="g33_g32" from="g33" to="g32" priority="2" type="town1">
        <lane id="g33_g32_0" index="0" speed="13.89" length="159.40" width="3.30" shape="508.35,506.70 508.35,347.30"/>
    </edge>

    <tlLogic id="g11" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="g12" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="g21" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="g22" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
    </tlLogic>

    <junction id="g00" type="priority" x="0.00" y="0.00" incLanes="g01_g00_0 g10_g00_0" intLanes=":g00_0_0 :g00_1_0" shape="-3.30,3.30 3.30,3.30 3.30,-3.30 1.28,-3.12 -0.37,-2.57 -1.65,-1.65 -2.57,-0.37 -3.12,1.28">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="g01" type="priority" x="0.00" y="170.00" incLanes="g02_g01_0 g11_g01_0 g11_g01_1 g00_g01_0" intLanes=":g01_0_0 :g01_1_0 :g01_2_0 :g01_3_0 :g01_4_0 :g01_5_0" shape="-3.30,180.60 3.30,180.60 3.74,178.38 4.30,177.60 5.08,177.04 6.08,176.71 7.30,176.60 7.30,163.40 5.08,162.96 4.30,162.40 3.74,161.62 3.41,160.62 3.30,159.40 -3.30,159.40">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="g02" type="priority" x="0.00" y="340.00" incLanes="g03_g02_0 g12_g02_0 g01_g02_0" intLanes=":g02_0_0 :g02_6_0 :g02_2_0 :g02_3_0 :g02_4_0 :g02_5_0" shape="-3.30,347.30 3.30,347.30 3.74,345.08 4.30,344.30 5.08,343.74 6.08,343.41 7.30,343.30 7.30,336.70 5.08,336.26 4.30,335.70 3.74,334.92 3.41,333.92 3.30,332.70 -3.30,332.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="g03" type="priority" x="0.00" y="510.00" incLanes="g13_g03_0 g02_g03_0" intLanes=":g03_0_0 :g03_1_0" shape="3.30,513.30 3.30,506.70 -3.30,506.70 -3.12,508.72 -2.57,510.37 -1.65,511.65 -0.37,512.57 1.28,513.12">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="g10" type="priority" x="170.00" y="0.00" incLanes="g11_g10_0 g20_g10_0 g00_g10_0" intLanes=":g10_0_0 :g10_1_0 :g10_2_0 :g10_3_0 :g10_4_0 :g10_6_0" shape="166.70,7.30 173.30,7.30 173.74,5.08 174.30,4.30 175.08,3.74 176.08,3.41 177.30,3.30 177.30,-3.30 162.70,-3.30 162.70,3.30 164.92,3.74 165.70,4.30 166.26,5.08 166.59,6.08">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="g11" type="traffic_light" x="170.00" y="170.00" incLanes="g12_g11_0 g21_g11_0 g21_g11_1 g10_g11_0 g01_g11_0 g01_g11_1" intLanes=":g11_0_0 :g11_1_0 :g11_14_0 :g11_3_0 :g11_4_0 :g11_4_1 :g11_15_0 :g11_7_0 :g11_8_0 :g11_16_0 :g11_10_0 :g11_11_0 :g11_11_1 :g11_17_0" shape="166.70,180.60 173.30,180.60 173.74,178.38 174.30,177.60 175.08,177.04 176.08,176.71 177.30,176.60 177.30,163.40 175.08,162.96 174.30,162.40 173.74,161.62 173.41,160.62 173.30,159.40 166.70,159.40 166.26,161.62 165.70,162.40 164.92,162.96 163.92,163.29 162.70,163.40 162.70,176.60 164.92,177.04 165.70,177.60 166.26,178.38 166.59,179.38">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="g12" type="traffic_light" x="170.00" y="340.00" incLanes="g13_g12_0 g22_g12_0 g11_g12_0 g02_g12_0" intLanes=":g12_0_0 :g12_1_0 :g12_12_0 :g12_3_0 :g12_4_0 :g12_13_0 :g12_6_0 :g12_7_0 :g12_14_0 :g12_9_0 :g12_10_0 :g12_15_0" shape="166.70,347.30 173.30,347.30 173.74,345.08 174.30,344.30 175.08,343.74 176.08,343.41 177.30,343.30 177.30,336.70 175.08,336.26 174.30,335.70 173.74,334.92 173.41,333.92 173.30,332.70 166.70,332.70 166.26,334.92 165.70,335.70 164.92,336.26 163.92,336.59 162.70,336.70 162.70,343.30 164.92,343.74 165.70,344.30 166.26,345.08 166.59,346.08">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="g13" type="priority" x="170.00" y="510.00" incLanes="g23_g13_0 g12_g13_0 g03_g13_0" intLanes=":g13_0_0 :g13_6_0 :g13_2_0 :g13_3_0 :g13_4_0 :g13_5_0" shape="177.30,513.30 177.30,506.70 175.08,506.26 174.30,505.70 173.74,504.92 173.41,503.92 173.30,502.70 166.70,502.70 166.26,504.92 165.70,505.70 164.92,506.26 163.92,506.59 162.70,506.70 162.70,513.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="g20" type="priority" x="340.00" y="0.00" incLanes="g21_g20_0 g21_g20_1 g30_g20_0 g10_g20_0" intLanes=":g20_0_0 :g20_1_0 :g20_2_0 :g20_3_0 :g20_4_0 :g20_5_0" shape="333.40,7.30 346.60,7.30 347.04,5.08 347.60,4.30 348.38,3.74 349.38,3.41 350.60,3.30 350.60,-3.30 329.40,-3.30 329.40,3.30 331.62,3.74 332.40,4.30 332.96,5.08 333.29,6.08">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001010" foes="001010" cont="0"/>
    </junction>
    <junction id="g21" type="traffic_light" x="340.00" y="170.00" incLanes="g22_g21_0 g22_g21_1 g31_g21_0 g31_g21_1 g20_g21_0 g20_g21_1 g11_g21_0 g11_g21_1" intLanes=":g21_0_0 :g21_1_0 :g21_1_1 :g21_16_0 :g21_4_0 :g21_5_0 :g21_5_1 :g21_17_0 :g21_8_0 :g21_9_0 :g21_9_1 :g21_18_0 :g21_12_0 :g21_13_0 :g21_13_1 :g21_19_0" shape="333.40,180.60 346.60,180.60 347.04,178.38 347.60,177.60 348.38,177.04 349.38,176.71 350.60,176.60 350.60,163.40 348.38,162.96 347.60,162.40 347.04,161.62 346.71,160.62 346.60,159.40 333.40,159.40 332.96,161.62 332.40,162.40 331.62,162.96 330.62,163.29 329.40,163.40 329.40,176.60 331.62,177.04 332.40,177.60 332.96,178.38 333.29,179.38">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="g22" type="traffic_light" x="340.00" y="340.00" incLanes="g23_g22_0 g23_g22_1 g32_g22_0 g21_g22_0 g21_g22_1 g12_g22_0" intLanes=":g22_0_0 :g22_1_0 :g22_1_1 :g22_14_0 :g22_4_0 :g22_5_0 :g22_15_0 :g22_7_0 :g22_8_0 :g22_8_1 :g22_16_0 :g22_11_0 :g22_12_0 :g22_17_0" shape="333.40,347.30 346.60,347.30 347.04,345.08 347.60,344.30 348.38,343.74 349.38,343.41 350.60,343.30 350.60,336.70 348.38,336.26 347.60,335.70 347.04,334.92 346.71,333.92 346.60,332.70 333.40,332.70 332.96,334.92 332.40,335.70 331.62,336.26 330.62,336.59 329.40,336.70 329.40,343.30 331.62,343.74 332.40,344.30 332.96,345.08 333.29,346.08">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="g23" type="priority" x="340.00" y="510.00" incLanes="g33_g23_0 g22_g23_0 g22_g23_1 g13_g23_0" intLanes=":g23_0_0 :g23_1_0 :g23_2_0 :g23_3_0 :g23_4_0 :g23_5_0" shape="350.60,513.30 350.60,506.70 348.38,506.26 347.60,505.70 347.04,504.92 346.71,503.92 346.60,502.70 333.40,502.70 332.96,504.92 332.40,505.70 331.62,506.26 330.62,506.59 329.40,506.70 329.40,513.30">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="g30" type="priority" x="510.00" y="0.00" incLanes="g31_g30_0 g20_g30_0" intLanes=":g30_0_0 :g30_1_0" shape="506.70,3.30 513.30,3.30 513.12,1.28 512.57,-0.37 511.65,-1.65 510.37,-2.57 508.72,-3.12 506.70,-3.30">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="g31" type="priority" x="510.00" y="170.00" incLanes="g32_g31_0 g30_g31_0 g21_g31_0 g21_g31_1" intLanes=":g31_0_0 :g31_1_0 :g31_2_0 :g31_3_0 :g31_4_0 :g31_5_0" shape="506.70,180.60 513.30,180.60 513.30,159.40 506.70,159.40 506.26,161.62 505.70,162.40 504.92,162.96 503.92,163.29 502.70,163.40 502.70,176.60 504.92,177.04 505.70,177.60 506.26,178.38 506.59,179.38">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="g32" type="priority" x="510.00" y="340.00" incLanes="g33_g32_0 g31_g32_0 g22_g32_0" intLanes=":g32_0_0 :g32_1_0 :g32_2_0 :g32_6_0 :g32_4_0 :g32_5_0" shape="506.70,347.30 513.30,347.30 513.30,332.70 506.70,332.70 506.26,334.92 505.70,335.70 504.92,336.26 503.92,336.59 502.70,336.70 502.70,343.30 504.92,343.74 505.70,344.30 506.26,345.08 506.59,346.08">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="g33" type="priority" x="510.00" y="510.00" incLanes="g32_g33_0 g23_g33_0" intLanes=":g33_0_0 :g33_1_0" shape="513.30,506.70 506.70,506.70 506.70,513.30 508.72,513.12 510.37,512.57 511.65,511.65 512.57,510.37 513.12,508.72">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":g02_6_0" type="internal" x="-0.96" y="343.16" incLanes=":g02_1_0 g01_g02_0" intLanes=":g02_3_0 :g02_4_0 :g02_5_0"/>
    <junction id=":g10_6_0" type="internal" x="166.84" y="-0.96" incLanes=":g10_5_0 g20_g10_0" intLanes=":g10_1_0 :g10_2_0 :g10_3_0"/>
    <junction id=":g11_14_0" type="internal" x="169.06" y="174.89" incLanes=":g11_2_0 g10_g11_0" intLanes=":g11_4_0 :g11_4_1 :g11_6_0 :g11_7_0 :g11_8_0 :g11_11_0 :g11_11_1 :g11_13_0"/>
    <junction id=":g11_15_0" type="internal" x="173.54" y="170.91" incLanes=":g11_6_0 g01_g11_0 g01_g11_1" intLanes=":g11_1_0 :g11_2_0 :g11_8_0 :g11_9_0 :g11_10_0 :g11_11_0 :g11_11_1"/>
    <junction id=":g11_16_0" type="internal" x="170.94" y="165.11" incLanes=":g11_9_0 g12_g11_0" intLanes=":g11_0_0 :g11_1_0 :g11_4_0 :g11_4_1 :g11_6_0 :g11_11_0 :g11_11_1 :g11_13_0"/>
    <junction id=":g11_17_0" type="internal" x="166.46" y="169.09" incLanes=":g11_13_0 g21_g11_0 g21_g11_1" intLanes=":g11_1_0 :g11_2_0 :g11_3_0 :g11_4_0 :g11_4_1 :g11_8_0 :g11_9_0"/>
    <junction id=":g12_12_0" type="internal" x="169.70" y="343.37" incLanes=":g12_2_0 g11_g12_0" intLanes=":g12_4_0 :g12_5_0 :g12_6_0 :g12_7_0 :g12_10_0 :g12_11_0"/>
    <junction id=":g12_13_0" type="internal" x="173.37" y="340.30" incLanes=":g12_5_0 g02_g12_0" intLanes=":g12_1_0 :g12_2_0 :g12_7_0 :g12_8_0 :g12_9_0 :g12_10_0"/>
    <junction id=":g12_14_0" type="internal" x="170.30" y="336.63" incLanes=":g12_8_0 g13_g12_0" intLanes=":g12_0_0 :g12_1_0 :g12_4_0 :g12_5_0 :g12_10_0 :g12_11_0"/>
    <junction id=":g12_15_0" type="internal" x="166.63" y="339.70" incLanes=":g12_11_0 g22_g12_0" intLanes=":g12_1_0 :g12_2_0 :g12_3_0 :g12_4_0 :g12_7_0 :g12_8_0"/>
    <junction id=":g13_6_0" type="internal" x="173.16" y="510.96" incLanes=":g13_1_0 g03_g13_0" intLanes=":g13_3_0 :g13_4_0 :g13_5_0"/>
    <junction id=":g21_16_0" type="internal" x="339.10" y="175.38" incLanes=":g21_3_0 g20_g21_0 g20_g21_1" intLanes=":g21_5_0 :g21_5_1 :g21_7_0 :g21_8_0 :g21_9_0 :g21_9_1 :g21_13_0 :g21_13_1 :g21_15_0"/>
    <junction id=":g21_17_0" type="internal" x="345.38" y="170.90" incLanes=":g21_7_0 g11_g21_0 g11_g21_1" intLanes=":g21_1_0 :g21_1_1 :g21_3_0 :g21_9_0 :g21_9_1 :g21_11_0 :g21_12_0 :g21_13_0 :g21_13_1"/>
    <junction id=":g21_18_0" type="internal" x="340.90" y="164.62" incLanes=":g21_11_0 g22_g21_0 g22_g21_1" intLanes=":g21_0_0 :g21_1_0 :g21_1_1 :g21_5_0 :g21_5_1 :g21_7_0 :g21_13_0 :g21_13_1 :g21_15_0"/>
    <junction id=":g21_19_0" type="internal" x="334.62" y="169.10" incLanes=":g21_15_0 g31_g21_0 g31_g21_1" intLanes=":g21_1_0 :g21_1_1 :g21_3_0 :g21_4_0 :g21_5_0 :g21_5_1 :g21_9_0 :g21_9_1 :g21_11_0"/>
    <junction id=":g22_14_0" type="internal" x="339.09" y="343.54" incLanes=":g22_3_0 g21_g22_0 g21_g22_1" intLanes=":g22_5_0 :g22_6_0 :g22_7_0 :g22_8_0 :g22_8_1 :g22_12_0 :g22_13_0"/>
    <junction id=":g22_15_0" type="internal" x="344.89" y="340.94" incLanes=":g22_6_0 g12_g22_0" intLanes=":g22_1_0 :g22_1_1 :g22_3_0 :g22_8_0 :g22_8_1 :g22_10_0 :g22_11_0 :g22_12_0"/>
    <junction id=":g22_16_0" type="internal" x="340.91" y="336.46" incLanes=":g22_10_0 g23_g22_0 g23_g22_1" intLanes=":g22_0_0 :g22_1_0 :g22_1_1 :g22_5_0 :g22_6_0 :g22_12_0 :g22_13_0"/>
    <junction id=":g22_17_0" type="internal" x="335.11" y="339.06" incLanes=":g22_13_0 g32_g22_0" intLanes=":g22_1_0 :g22_1_1 :g22_3_0 :g22_4_0 :g22_5_0 :g22_8_0 :g22_8_1 :g22_10_0"/>
    <junction id=":g32_6_0" type="internal" x="510.96" y="336.84" incLanes=":g32_3_0 g33_g32_0" intLanes=":g32_0_0 :g32_1_0 :g32_5_0"/>

    <connection from="g00_g01" to="g01_g11" fromLane="0" toLane="0" via=":g01_4_0" dir="r" state="M"/>
    <connection from="g00_g01" to="g01_g02" fromLane="0" toLane="0" via=":g01_5_0" dir="s" state="m"/>
    <connection from="g00_g10" to="g10_g20" fromLane="0" toLane="0" via=":g10_4_0" dir="s" state="M"/>
    <connection from="g00_g10" to="g10_g11" fromLane="0" toLane="0" via=":g10_5_0" dir="l" state="m"/>
    <connection from="g01_g00" to="g00_g10" fromLane="0" toLane="0" via=":g00_0_0" dir="l" state="M"/>
    <connection from="g01_g02" to="g02_g12" fromLane="0" toLane="0" via=":g02_4_0" dir="r" state="M"/>
    <connection from="g01_g02" to="g02_g03" fromLane="0" toLane="0" via=":g02_5_0" dir="s" state="M"/>
    <connection from="g01_g11" to="g11_g10" fromLane="0" toLane="0" via=":g11_10_0" tl="g11" linkIndex="10" dir="r" state="O"/>
    <connection from="g01_g11" to="g11_g21" fromLane="0" toLane="0" via=":g11_11_0" tl="g11" linkIndex="11" dir="s" state="O"/>
    <connection from="g01_g11" to="g11_g21" fromLane="1" toLane="1" via=":g11_11_1" tl="g11" linkIndex="12" dir="s" state="O"/>
    <connection from="g01_g11" to="g11_g12" fromLane="1" toLane="0" via=":g11_13_0" tl="g11" linkIndex="13" dir="l" state="o"/>
    <connection from="g02_g01" to="g01_g00" fromLane="0" toLane="0" via=":g01_0_0" dir="s" state="m"/>
    <connection from="g02_g01" to="g01_g11" fromLane="0" toLane="1" via=":g01_1_0" dir="l" state="m"/>
    <connection from="g02_g03" to="g03_g13" fromLane="0" toLane="0" via=":g03_1_0" dir="r" state="M"/>
    <connection from="g02_g12" to="g12_g11" fromLane="0" toLane="0" via=":g12_9_0" tl="g12" linkIndex="9" dir="r" state="o"/>
    <connection from="g02_g12" to="g12_g22" fromLane="0" toLane="0" via=":g12_10_0" tl="g12" linkIndex="10" dir="s" state="o"/>
    <connection from="g02_g12" to="g12_g13" fromLane="0" toLane="0" via=":g12_11_0" tl="g12" linkIndex="11" dir="l" state="o"/>
    <connection from="g03_g02" to="g02_g01" fromLane="0" toLane="0" via=":g02_0_0" dir="s" state="M"/>
    <connection from="g03_g02" to="g02_g12" fromLane="0" toLane="0" via=":g02_1_0" dir="l" state="m"/>
    <connection from="g03_g13" to="g13_g12" fromLane="0" toLane="0" via=":g13_4_0" dir="r" state="M"/>
    <connection from="g03_g13" to="g13_g23" fromLane="0" toLane="0" via=":g13_5_0" dir="s" state="M"/>
    <connection from="g10_g00" to="g00_g01" fromLane="0" toLane="0" via=":g00_1_0" dir="r" state="M"/>
    <connection from="g10_g11" to="g11_g21" fromLane="0" toLane="0" via=":g11_7_0" tl="g11" linkIndex="7" dir="r" state="o"/>
    <connection from="g10_g11" to="g11_g12" fromLane="0" toLane="0" via=":g11_8_0" tl="g11" linkIndex="8" dir="s" state="o"/>
    <connection from="g10_g11" to="g11_g01" fromLane="0" toLane="1" via=":g11_9_0" tl="g11" linkIndex="9" dir="l" state="o"/>
    <connection from="g10_g20" to="g20_g30" fromLane="0" toLane="0" via=":g20_4_0" dir="s" state="m"/>
    <connection from="g10_g20" to="g20_g21" fromLane="0" toLane="1" via=":g20_5_0" dir="l" state="m"/>
    <connection from="g11_g01" to="g01_g02" fromLane="0" toLane="0" via=":g01_2_0" dir="r" state="M"/>
    <connection from="g11_g01" to="g01_g00" fromLane="1" toLane="0" via=":g01_3_0" dir="l" state="M"/>
    <connection from="g11_g10" to="g10_g00" fromLane="0" toLane="0" via=":g10_0_0" dir="r" state="m"/>
    <connection from="g11_g10" to="g10_g20" fromLane="0" toLane="0" via=":g10_1_0" dir="l" state="m"/>
    <connection from="g11_g12" to="g12_g22" fromLane="0" toLane="0" via=":g12_6_0" tl="g12" linkIndex="6" dir="r" state="O"/>
    <connection from="g11_g12" to="g12_g13" fromLane="0" toLane="0" via=":g12_7_0" tl="g12" linkIndex="7" dir="s" state="O"/>
    <connection from="g11_g12" to="g12_g02" fromLane="0" toLane="0" via=":g12_8_0" tl="g12" linkIndex="8" dir="l" state="o"/>
    <connection from="g11_g21" to="g21_g20" fromLane="0" toLane="0" via=":g21_12_0" tl="g21" linkIndex="12" dir="r" state="o"/>
    <connection from="g11_g21" to="g21_g31" fromLane="0" toLane="0" via=":g21_13_0" tl="g21" linkIndex="13" dir="s" state="o"/>
    <connection from="g11_g21" to="g21_g31" fromLane="1" toLane="1" via=":g21_13_1" tl="g21" linkIndex="14" dir="s" state="o"/>
    <connection from="g11_g21" to="g21_g22" fromLane="1" toLane="1" via=":g21_15_0" tl="g21" linkIndex="15" dir="l" state="o"/>
    <connection from="g12_g02" to="g02_g03" fromLane="0" toLane="0" via=":g02_2_0" dir="r" state="m"/>
    <connection from="g12_g02" to="g02_g01" fromLane="0" toLane="0" via=":g02_3_0" dir="l" state="m"/>
    <connection from="g12_g11" to="g11_g01" fromLane="0" toLane="0" via=":g11_0_0" tl="g11" linkIndex="0" dir="r" state="o"/>
    <connection from="g12_g11" to="g11_g10" fromLane="0" toLane="0" via=":g11_1_0" tl="g11" linkIndex="1" dir="s" state="o"/>
    <connection from="g12_g11" to="g11_g21" fromLane="0" toLane="1" via=":g11_2_0" tl="g11" linkIndex="2" dir="l" state="o"/>
    <connection from="g12_g13" to="g13_g23" fromLane="0" toLane="0" via=":g13_2_0" dir="r" state="m"/>
    <connection from="g12_g13" to="g13_g03" fromLane="0" toLane="0" via=":g13_3_0" dir="l" state="m"/>
    <connection from="g12_g22" to="g22_g21" fromLane="0" toLane="0" via=":g22_11_0" tl="g22" linkIndex="11" dir="r" state="o"/>
    <connection from="g12_g22" to="g22_g32" fromLane="0" toLane="0" via=":g22_12_0" tl="g22" linkIndex="12" dir="s" state="o"/>
    <connection from="g12_g22" to="g22_g23" fromLane="0" toLane="1" via=":g22_13_0" tl="g22" linkIndex="13" dir="l" state="o"/>
    <connection from="g13_g03" to="g03_g02" fromLane="0" toLane="0" via=":g03_0_0" dir="l" state="M"/>
    <connection from="g13_g12" to="g12_g02" fromLane="0" toLane="0" via=":g12_0_0" tl="g12" linkIndex="0" dir="r" state="O"/>
    <connection from="g13_g12" to="g12_g11" fromLane="0" toLane="0" via=":g12_1_0" tl="g12" linkIndex="1" dir="s" state="O"/>
    <connection from="g13_g12" to="g12_g22" fromLane="0" toLane="0" via=":g12_2_0" tl="g12" linkIndex="2" dir="l" state="o"/>
    <connection from="g13_g23" to="g23_g22" fromLane="0" toLane="0" via=":g23_4_0" dir="r" state="M"/>
    <connection from="g13_g23" to="g23_g33" fromLane="0" toLane="0" via=":g23_5_0" dir="s" state="m"/>
    <connection from="g20_g10" to="g10_g11" fromLane="0" toLane="0" via=":g10_2_0" dir="r" state="M"/>
    <connection from="g20_g10" to="g10_g00" fromLane="0" toLane="0" via=":g10_3_0" dir="s" state="M"/>
    <connection from="g20_g21" to="g21_g31" fromLane="0" toLane="0" via=":g21_8_0" tl="g21" linkIndex="8" dir="r" state="O"/>
    <connection from="g20_g21" to="g21_g22" fromLane="0" toLane="0" via=":g21_9_0" tl="g21" linkIndex="9" dir="s" state="O"/>
    <connection from="g20_g21" to="g21_g22" fromLane="1" toLane="1" via=":g21_9_1" tl="g21" linkIndex="10" dir="s" state="O"/>
    <connection from="g20_g21" to="g21_g11" fromLane="1" toLane="1" via=":g21_11_0" tl="g21" linkIndex="11" dir="l" state="o"/>
    <connection from="g20_g30" to="g30_g31" fromLane="0" toLane="0" via=":g30_1_0" dir="l" state="M"/>
    <connection from="g21_g11" to="g11_g12" fromLane="0" toLane="0" via=":g11_3_0" tl="g11" linkIndex="3" dir="r" state="O"/>
    <connection from="g21_g11" to="g11_g01" fromLane="0" toLane="0" via=":g11_4_0" tl="g11" linkIndex="4" dir="s" state="O"/>
    <connection from="g21_g11" to="g11_g01" fromLane="1" toLane="1" via=":g11_4_1" tl="g11" linkIndex="5" dir="s" state="O"/>
    <connection from="g21_g11" to="g11_g10" fromLane="1" toLane="0" via=":g11_6_0" tl="g11" linkIndex="6" dir="l" state="o"/>
    <connection from="g21_g20" to="g20_g10" fromLane="0" toLane="0" via=":g20_0_0" dir="r" state="M"/>
    <connection from="g21_g20" to="g20_g30" fromLane="1" toLane="0" via=":g20_1_0" dir="l" state="M"/>
    <connection from="g21_g22" to="g22_g32" fromLane="0" toLane="0" via=":g22_7_0" tl="g22" linkIndex="7" dir="r" state="O"/>
    <connection from="g21_g22" to="g22_g23" fromLane="0" toLane="0" via=":g22_8_0" tl="g22" linkIndex="8" dir="s" state="O"/>
    <connection from="g21_g22" to="g22_g23" fromLane="1" toLane="1" via=":g22_8_1" tl="g22" linkIndex="9" dir="s" state="O"/>
    <connection from="g21_g22" to="g22_g12" fromLane="1" toLane="0" via=":g22_10_0" tl="g22" linkIndex="10" dir="l" state="o"/>
    <connection from="g21_g31" to="g31_g30" fromLane="0" toLane="0" via=":g31_4_0" dir="r" state="M"/>
    <connection from="g21_g31" to="g31_g32" fromLane="1" toLane="0" via=":g31_5_0" dir="l" state="M"/>
    <connection from="g22_g12" to="g12_g13" fromLane="0" toLane="0" via=":g12_3_0" tl="g12" linkIndex="3" dir="r" state="o"/>
    <connection from="g22_g12" to="g12_g02" fromLane="0" toLane="0" via=":g12_4_0" tl="g12" linkIndex="4" dir="s" state="o"/>
    <connection from="g22_g12" to="g12_g11" fromLane="0" toLane="0" via=":g12_5_0" tl="g12" linkIndex="5" dir="l" state="o"/>
    <connection from="g22_g21" to="g21_g11" fromLane="0" toLane="0" via=":g21_0_0" tl="g21" linkIndex="0" dir="r" state="O"/>
    <connection from="g22_g21" to="g21_g20" fromLane="0" toLane="0" via=":g21_1_0" tl="g21" linkIndex="1" dir="s" state="O"/>
    <connection from="g22_g21" to="g21_g20" fromLane="1" toLane="1" via=":g21_1_1" tl="g21" linkIndex="2" dir="s" state="O"/>
    <connection from="g22_g21" to="g21_g31" fromLane="1" toLane="1" via=":g21_3_0" tl="g21" linkIndex="3" dir="l" state="o"/>
    <connection from="g22_g23" to="g23_g33" fromLane="0" toLane="0" via=":g23_2_0" dir="r" state="M"/>
    <connection from="g22_g23" to="g23_g13" fromLane="1" toLane="0" via=":g23_3_0" dir="l" state="M"/>
    <connection from="g22_g32" to="g32_g31" fromLane="0" toLane="0" via=":g32_4_0" dir="r" state="m"/>
    <connection from="g22_g32" to="g32_g33" fromLane="0" toLane="0" via=":g32_5_0" dir="l" state="m"/>
    <connection from="g23_g13" to="g13_g03" fromLane="0" toLane="0" via=":g13_0_0" dir="s" state="M"/>
    <connection from="g23_g13" to="g13_g12" fromLane="0" toLane="0" via=":g13_1_0" dir="l" state="m"/>
    <connection from="g23_g22" to="g22_g12" fromLane="0" toLane="0" via=":g22_0_0" tl="g22" linkIndex="0" dir="r" state="O"/>
    <connection from="g23_g22" to="g22_g21" fromLane="0" toLane="0" via=":g22_1_0" tl="g22" linkIndex="1" dir="s" state="O"/>
    <connection from="g23_g22" to="g22_g21" fromLane="1" toLane="1" via=":g22_1_1" tl="g22" linkIndex="2" dir="s" state="O"/>
    <connection from="g23_g22" to="g22_g32" fromLane="1" toLane="0" via=":g22_3_0" tl="g22" linkIndex="3" dir="l" state="o"/>
    <connection from="g23_g33" to="g33_g32" fromLane="0" toLane="0" via=":g33_1_0" dir="r" state="M"/>
    <connection from="g30_g20" to="g20_g21" fromLane="0" toLane="0" via=":g20_2_0" dir="r" state="M"/>
    <connection from="g30_g20" to="g20_g10" fromLane="0" toLane="0" via=":g20_3_0" dir="s" state="m"/>
    <connection from="g30_g31" to="g31_g32" fromLane="0" toLane="0" via=":g31_2_0" dir="s" state="m"/>
    <connection from="g30_g31" to="g31_g21" fromLane="0" toLane="1" via=":g31_3_0" dir="l" state="m"/>
    <connection from="g31_g21" to="g21_g22" fromLane="0" toLane="0" via=":g21_4_0" tl="g21" linkIndex="4" dir="r" state="o"/>
    <connection from="g31_g21" to="g21_g11" fromLane="0" toLane="0" via=":g21_5_0" tl="g21" linkIndex="5" dir="s" state="o"/>
    <connection from="g31_g21" to="g21_g11" fromLane="1" toLane="1" via=":g21_5_1" tl="g21" linkIndex="6" dir="s" state="o"/>
    <connection from="g31_g21" to="g21_g20" fromLane="1" toLane="1" via=":g21_7_0" tl="g21" linkIndex="7" dir="l" state="o"/>
    <connection from="g31_g30" to="g30_g20" fromLane="0" toLane="0" via=":g30_0_0" dir="r" state="M"/>
    <connection from="g31_g32" to="g32_g33" fromLane="0" toLane="0" via=":g32_2_0" dir="s" state="M"/>
    <connection from="g31_g32" to="g32_g22" fromLane="0" toLane="0" via=":g32_3_0" dir="l" state="m"/>
    <connection from="g32_g22" to="g22_g23" fromLane="0" toLane="0" via=":g22_4_0" tl="g22" linkIndex="4" dir="r" state="o"/>
    <connection from="g32_g22" to="g22_g12" fromLane="0" toLane="0" via=":g22_5_0" tl="g22" linkIndex="5" dir="s" state="o"/>
    <connection from="g32_g22" to="g22_g21" fromLane="0" toLane="1" via=":g22_6_0" tl="g22" linkIndex="6" dir="l" state="o"/>
    <connection from="g32_g31" to="g31_g21" fromLane="0" toLane="0" via=":g31_0_0" dir="r" state="M"/>
    <connection from="g32_g31" to="g31_g30" fromLane="0" toLane="0" via=":g31_1_0" dir="s" state="m"/>
    <connection from="g32_g33" to="g33_g23" fromLane="0" toLane="0" via=":g33_0_0" dir="l" state="M"/>
    <connection from="g33_g23" to="g23_g13" fromLane="0" toLane="0" via=":g23_0_0" dir="s" state="m"/>
    <connection from="g33_g23" to="g23_g22" fromLane="0" toLane="1" via=":g23_1_0" dir="l" state="m"/>
    <connection from="g33_g32" to="g32_g22" fromLane="0" toLane="0" via=":g32_0_0" dir="r" state="M"/>
    <connection from="g33_g32" to="g32_g31" fromLane="0" toLane="0" via=":g32_1_0" dir="s" state="M"/>

    <connection from=":g00_0" to="g00_g10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g00_1" to="g00_g01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g01_0" to="g01_g00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_1" to="g01_g11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g01_2" to="g01_g02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g01_3" to="g01_g00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g01_4" to="g01_g11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g01_5" to="g01_g02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_0" to="g02_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_1" to="g02_g12" fromLane="0" toLane="0" via=":g02_6_0" dir="l" state="m"/>
    <connection from=":g02_6" to="g02_g12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g02_2" to="g02_g03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g02_3" to="g02_g01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g02_4" to="g02_g12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g02_5" to="g02_g03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g03_0" to="g03_g02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g03_1" to="g03_g13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g10_0" to="g10_g00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g10_1" to="g10_g20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g10_2" to="g10_g11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g10_3" to="g10_g00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_4" to="g10_g20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_5" to="g10_g11" fromLane="0" toLane="0" via=":g10_6_0" dir="l" state="m"/>
    <connection from=":g10_6" to="g10_g11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g11_0" to="g11_g01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g11_1" to="g11_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_2" to="g11_g21" fromLane="0" toLane="1" via=":g11_14_0" dir="l" state="m"/>
    <connection from=":g11_14" to="g11_g21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g11_3" to="g11_g12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g11_4" to="g11_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_4" to="g11_g01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":g11_6" to="g11_g10" fromLane="0" toLane="0" via=":g11_15_0" dir="l" state="m"/>
    <connection from=":g11_15" to="g11_g10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g11_7" to="g11_g21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g11_8" to="g11_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_9" to="g11_g01" fromLane="0" toLane="1" via=":g11_16_0" dir="l" state="m"/>
    <connection from=":g11_16" to="g11_g01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g11_10" to="g11_g10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g11_11" to="g11_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_11" to="g11_g21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":g11_13" to="g11_g12" fromLane="0" toLane="0" via=":g11_17_0" dir="l" state="m"/>
    <connection from=":g11_17" to="g11_g12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g12_0" to="g12_g02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g12_1" to="g12_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_2" to="g12_g22" fromLane="0" toLane="0" via=":g12_12_0" dir="l" state="m"/>
    <connection from=":g12_12" to="g12_g22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g12_3" to="g12_g13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g12_4" to="g12_g02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_5" to="g12_g11" fromLane="0" toLane="0" via=":g12_13_0" dir="l" state="m"/>
    <connection from=":g12_13" to="g12_g11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g12_6" to="g12_g22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g12_7" to="g12_g13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_8" to="g12_g02" fromLane="0" toLane="0" via=":g12_14_0" dir="l" state="m"/>
    <connection from=":g12_14" to="g12_g02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g12_9" to="g12_g11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g12_10" to="g12_g22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_11" to="g12_g13" fromLane="0" toLane="0" via=":g12_15_0" dir="l" state="m"/>
    <connection from=":g12_15" to="g12_g13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g13_0" to="g13_g03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g13_1" to="g13_g12" fromLane="0" toLane="0" via=":g13_6_0" dir="l" state="m"/>
    <connection from=":g13_6" to="g13_g12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g13_2" to="g13_g23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g13_3" to="g13_g03" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g13_4" to="g13_g12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g13_5" to="g13_g23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_0" to="g20_g10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g20_1" to="g20_g30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g20_2" to="g20_g21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g20_3" to="g20_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_4" to="g20_g30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_5" to="g20_g21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g21_0" to="g21_g11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g21_1" to="g21_g20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_1" to="g21_g20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":g21_3" to="g21_g31" fromLane="0" toLane="1" via=":g21_16_0" dir="l" state="m"/>
    <connection from=":g21_16" to="g21_g31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g21_4" to="g21_g22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g21_5" to="g21_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_5" to="g21_g11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":g21_7" to="g21_g20" fromLane="0" toLane="1" via=":g21_17_0" dir="l" state="m"/>
    <connection from=":g21_17" to="g21_g20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g21_8" to="g21_g31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g21_9" to="g21_g22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_9" to="g21_g22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":g21_11" to="g21_g11" fromLane="0" toLane="1" via=":g21_18_0" dir="l" state="m"/>
    <connection from=":g21_18" to="g21_g11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g21_12" to="g21_g20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g21_13" to="g21_g31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_13" to="g21_g31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":g21_15" to="g21_g22" fromLane="0" toLane="1" via=":g21_19_0" dir="l" state="m"/>
    <connection from=":g21_19" to="g21_g22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g22_0" to="g22_g12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g22_1" to="g22_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_1" to="g22_g21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":g22_3" to="g22_g32" fromLane="0" toLane="0" via=":g22_14_0" dir="l" state="m"/>
    <connection from=":g22_14" to="g22_g32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g22_4" to="g22_g23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g22_5" to="g22_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_6" to="g22_g21" fromLane="0" toLane="1" via=":g22_15_0" dir="l" state="m"/>
    <connection from=":g22_15" to="g22_g21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g22_7" to="g22_g32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g22_8" to="g22_g23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_8" to="g22_g23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":g22_10" to="g22_g12" fromLane="0" toLane="0" via=":g22_16_0" dir="l" state="m"/>
    <connection from=":g22_16" to="g22_g12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g22_11" to="g22_g21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g22_12" to="g22_g32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_13" to="g22_g23" fromLane="0" toLane="1" via=":g22_17_0" dir="l" state="m"/>
    <connection from=":g22_17" to="g22_g23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g23_0" to="g23_g13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g23_1" to="g23_g22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g23_2" to="g23_g33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g23_3" to="g23_g13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g23_4" to="g23_g22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g23_5" to="g23_g33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g30_0" to="g30_g20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g30_1" to="g30_g31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g31_0" to="g31_g21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g31_1" to="g31_g30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g31_2" to="g31_g32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g31_3" to="g31_g21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g31_4" to="g31_g30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g31_5" to="g31_g32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g32_0" to="g32_g22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g32_1" to="g32_g31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g32_2" to="g32_g33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g32_3" to="g32_g22" fromLane="0" toLane="0" via=":g32_6_0" dir="l" state="m"/>
    <connection from=":g32_6" to="g32_g22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g32_4" to="g32_g31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g32_5" to="g32_g33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g33_0" to="g33_g23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g33_1" to="g33_g32" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
