package io.github.cnl.persist;

import java.io.IOException;
import java.nio.file.Path;

/**
 * The arm sidecar that older versions of cnl wrote beside a learner file ({@code MODEL.arm.json}:
 * format {@code cnl-arm}, version 1, with the fields {@code joints}, {@code armLength} and
 * {@code angleUnit}). Models are one file now; this reads the old pairs so they still load. The
 * values are checked for form only (types, no other field); their meaning is the arm task's.
 *
 * <p><b>Not part of the stable API</b>: public for the arm task's model file
 * ({@code io.github.cnl.tasks.arm.ArmModelFile}); it may change in any release.
 *
 * @param joints the number of joints
 * @param armLength the arm's length
 * @param angleUnit the name of the angle unit, as written
 */
public record LegacyArmSidecar(int joints, double armLength, String angleUnit) {

    /** The sidecar's format name. */
    public static final String FORMAT = "cnl-arm";

    /** The only version of the sidecar. */
    public static final int VERSION = 1;

    /**
     * Reads a sidecar. Needs the optional {@code com.fasterxml.jackson.core:jackson-core}.
     *
     * @param sidecar the file
     * @return its values
     * @throws IOException if it cannot be read, or is not a sidecar of this format and version
     *     ({@link InvalidLearnerFileException} says which)
     * @throws IllegalStateException if jackson-core is not on the class path
     */
    public static LegacyArmSidecar read(Path sidecar) throws IOException {
        JacksonCheck.require();
        try {
            JsonObject root = LearnerFile.readRoot(sidecar, "a cnl arm sidecar");
            LearnerJsonDecoder.checkFormat(root, FORMAT, VERSION, VERSION);
            int joints = root.intValue("joints");
            double armLength = root.doubleValue("armLength");
            String unit = root.string("angleUnit");
            root.requireNoOtherFields();
            return new LegacyArmSidecar(joints, armLength, unit);
        } catch (NoClassDefFoundError e) {
            throw JacksonCheck.missing(e);
        }
    }
}
