<?xml version="1.0" encoding="utf-8"?>
<!-- check-glossy-direct.xml with Mitsuba's default microfacet distribution, Beckmann's: every roughconductor
     says no distribution, so the loader must take Mitsuba's default as Mitsuba does. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="direct"/>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4" target="0, 0.45, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="96"/>
            <integer name="height" value="64"/>
            <rfilter type="box"/>
        </film>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
    </sensor>

    <emitter type="constant">
        <rgb name="radiance" value="0.05, 0.07, 0.1"/>
    </emitter>

    <!-- floor and back wall, wide enough that the camera sees no sky -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="6"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.6, 0.55"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="6" y="3"/>
            <translate y="2.5" z="-2"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.3, 0.4, 0.3"/>
        </bsdf>
    </shape>

    <!-- a rectangle light above the balls, between them and the camera, facing down and away from the camera -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="0.3"/>
            <rotate x="1" angle="120"/>
            <translate y="2.0" z="1.8"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="20, 18, 16"/>
        </emitter>
    </shape>

    <!-- a gold ball of alpha 0.1 (a small, bright highlight) and a blue ball of alpha 0.4 (a broad one) -->
    <shape type="sphere">
        <point name="center" x="-0.45" y="0.35" z="0.3"/>
        <float name="radius" value="0.35"/>
        <bsdf type="roughconductor">
            
            <float name="alpha" value="0.1"/>
            <string name="material" value="none"/>
            <rgb name="specular_reflectance" value="0.95, 0.75, 0.4"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.5" y="0.4" z="0"/>
        <float name="radius" value="0.4"/>
        <bsdf type="roughconductor">
            
            <float name="alpha" value="0.4"/>
            <string name="material" value="none"/>
            <rgb name="specular_reflectance" value="0.55, 0.7, 0.95"/>
        </bsdf>
    </shape>

    <!-- two-sided, its front turned away from the camera and the light: its back reflects the light's highlight -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.35" y="0.3"/>
            <rotate y="1" angle="180"/>
            <rotate x="1" angle="-21"/>
            <rotate y="1" angle="20"/>
            <translate x="-1.15" y="0.5" z="-0.4"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="roughconductor">
                
                <float name="alpha" value="0.1"/>
                <string name="material" value="none"/>
                <rgb name="specular_reflectance" value="0.95, 0.6, 0.5"/>
            </bsdf>
        </bsdf>
    </shape>

    <!-- one-sided, turned the same way on the right: black from here -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.3" y="0.3"/>
            <rotate y="1" angle="180"/>
            <rotate x="1" angle="-21"/>
            <rotate y="1" angle="-20"/>
            <translate x="1.35" y="0.5" z="-0.6"/>
        </transform>
        <bsdf type="roughconductor">
            
            <float name="alpha" value="0.4"/>
            <string name="material" value="none"/>
            <rgb name="specular_reflectance" value="0.8, 0.8, 0.8"/>
        </bsdf>
    </shape>
</scene>
