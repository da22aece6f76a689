<?xml version="1.0" encoding="utf-8"?>
<!-- A check of the loader against Mitsuba: direct light (Method 2) with a vertical field of view on a wide film,
     a tilted camera, the default (Gaussian) pixel filter, transforms applied in document order to cubes, rectangles,
     disks and spheres, a sphere light and a rectangle light, a one-sided surface seen from the back, a two-sided
     one, a mirror, water glass and a dim uniform sky. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="lamp" value="6"/>

    <integrator type="direct"/>

    <sensor type="perspective">
        <float name="fov" value="42"/>
        <string name="fov_axis" value="y"/>
        <transform name="to_world">
            <lookat origin="0.4, 1.3, 4.6" target="0, 0.55, 0" up="0.15, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="96"/>
            <integer name="height" value="64"/>
        </film>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
    </sensor>

    <bsdf type="diffuse" id="grey">
        <rgb name="reflectance" value="0.6"/>
    </bsdf>

    <emitter type="constant">
        <rgb name="radiance" value="0.05, 0.07, 0.1"/>
    </emitter>

    <!-- floor: the unit rectangle scaled, then turned to face +y (floor and wall wide enough that the camera sees no sky:
         a pixel that sees only the sky has no variance to score it by) -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="6"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <ref id="grey"/>
    </shape>

    <!-- back wall, scaled unevenly, reflectance as a float -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="6" y="3"/>
            <translate y="2.5" z="-2"/>
        </transform>
        <bsdf type="diffuse">
            <float name="reflectance" value="0.4"/>
        </bsdf>
    </shape>

    <!-- a box: scaled, turned about y, raised onto the floor -->
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.3" y="0.55" z="0.3"/>
            <rotate y="1" angle="30"/>
            <translate x="-0.9" y="0.55" z="-0.6"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.7, 0.15, 0.1"/>
        </bsdf>
    </shape>

    <!-- a sphere by centre and radius -->
    <shape type="sphere">
        <point name="center" x="0.75" y="0.4" z="-0.2"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.15, 0.3, 0.7"/>
        </bsdf>
    </shape>

    <!-- a sphere light by to_world -->
    <shape type="sphere">
        <transform name="to_world">
            <scale value="0.2"/>
            <translate x="-0.2" y="1.9" z="0.4"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="$lamp, 5, 3.5"/>
        </emitter>
    </shape>

    <!-- a rectangle light leaning towards the scene -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="0.3"/>
            <rotate x="1" angle="55"/>
            <rotate y="1" angle="-30"/>
            <translate x="1.4" y="1.9" z="-0.9"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="3, 4, 5"/>
        </emitter>
    </shape>

    <!-- a disk on the floor, turned; without a bsdf, Mitsuba's default: diffuse, reflectance 0.5 -->
    <shape type="disk">
        <transform name="to_world">
            <scale value="0.35"/>
            <rotate x="1" angle="-90"/>
            <translate x="-0.1" y="0.002" z="0.9"/>
        </transform>
    </shape>

    <!-- one-sided, its front away from the camera: black from here -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.25" y="0.35"/>
            <rotate y="1" angle="160"/>
            <translate x="-1.6" y="0.6" z="0.6"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.9"/>
        </bsdf>
    </shape>

    <!-- two-sided, also turned away: lit on its back as on its front -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.25" y="0.35"/>
            <rotate y="1" angle="200"/>
            <translate x="1.7" y="0.6" z="0.7"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="diffuse">
                <rgb name="reflectance" value="0.9, 0.8, 0.3"/>
            </bsdf>
        </bsdf>
    </shape>

    <!-- a tinted mirror ball and a ball of water -->
    <shape type="sphere">
        <point name="center" x="0.05" y="0.25" z="0.1"/>
        <float name="radius" value="0.25"/>
        <bsdf type="conductor">
            <string name="material" value="none"/>
            <rgb name="specular_reflectance" value="0.9, 0.85, 0.6"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.9" y="0.22" z="0.9"/>
        <float name="radius" value="0.22"/>
        <bsdf type="dielectric">
            <string name="int_ior" value="water"/>
            <float name="ext_ior" value="1.0"/>
        </bsdf>
    </shape>
</scene>
