package io.github.cnl.persist;

import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.core.ContextLearner;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Objects;

/**
 * Saves and loads an {@link ArmModel}: the learner as a {@link LearnerFile} at the given path, and
 * the arm in a small sidecar next to it, {@code <model>.arm.json}:
 *
 * <pre>{@code
 * {"format": "cnl-arm", "version": 1, "joints": 3, "armLength": 50.0, "angleUnit": "CENTIRADIAN"}
 * }</pre>
 *
 * <p>Both files are written atomically, the learner first. Needs jackson-core like
 * {@link LearnerFile}.
 */
public final class ArmModelFile {

    /** The value of the {@code "format"} field of an arm sidecar. */
    public static final String FORMAT = "cnl-arm";
    /** The sidecar version this cnl writes and reads. */
    public static final int VERSION = 1;

    private ArmModelFile() {
    }

    /**
     * @param model the path of a model's learner file
     * @return the path of its sidecar, {@code <model>.arm.json} in the same directory
     */
    public static Path sidecar(Path model) {
        Objects.requireNonNull(model, "model");
        Path name = model.getFileName();
        if (name == null) {
            throw new IllegalArgumentException("model must name a file, got " + model);
        }
        return model.resolveSibling(name + ".arm.json");
    }

    /**
     * Saves a learner of an arm of equal segments with angles in {@link AngleUnit#CENTIRADIAN}, the
     * unit of the paper's study and of {@link io.github.cnl.tasks.arm.InverseKinematicsTask}'s default.
     *
     * @param model the learner file to write; the sidecar goes next to it
     * @param learner the learner, with {@code joints + 1} perceptions
     * @param joints the number of joints, at least 2
     * @param armLength the stretched length of the arm, finite and &gt; 0
     * @throws IOException if a file cannot be written
     * @throws IllegalArgumentException if the arm is invalid or does not fit the learner
     * @throws IllegalStateException if jackson-core is not on the class path
     */
    public static void write(Path model, ContextLearner learner, int joints, double armLength) throws IOException {
        write(model, new ArmModel(learner, joints, armLength, AngleUnit.CENTIRADIAN));
    }

    /**
     * Saves a learner with the arm it was trained on.
     *
     * @param model the learner file to write; the sidecar goes next to it
     * @param armModel the learner and its arm
     * @throws IOException if a file cannot be written
     * @throws IllegalStateException if jackson-core is not on the class path
     */
    public static void write(Path model, ArmModel armModel) throws IOException {
        Objects.requireNonNull(armModel, "armModel");
        Path sidecar = sidecar(model);
        JacksonCheck.require();
        LearnerFile.write(armModel.learner().exportState(), model);
        try {
            AtomicFile.write(sidecar, out -> ArmSidecarWriter.write(armModel, out));
        } catch (NoClassDefFoundError e) {
            throw JacksonCheck.missing(e);
        }
    }

    /**
     * Loads a model saved by {@link #write}: reads the sidecar, then the learner file, which must
     * hold a learner of {@code joints + 1} perceptions.
     *
     * @param model the learner file; its sidecar must be next to it
     * @return the restored learner, which continues exactly as the saved one would have, and its arm
     * @throws InvalidLearnerFileException if either file is refused; the message names the file and why
     * @throws IOException if a file cannot be read
     * @throws IllegalStateException if jackson-core is not on the class path
     */
    public static ArmModel read(Path model) throws IOException {
        Path sidecar = sidecar(model);
        JacksonCheck.require();
        try {
            JsonObject root = LearnerFile.readRoot(sidecar, "a cnl arm sidecar");
            LearnerJsonDecoder.checkFormat(root, FORMAT, VERSION);
            int joints = root.intValue("joints");
            double armLength = root.doubleValue("armLength");
            String unitName = root.string("angleUnit");
            root.requireNoOtherFields();
            AngleUnit unit;
            try {
                unit = AngleUnit.valueOf(unitName);
            } catch (IllegalArgumentException e) {
                throw root.corrupted("angleUnit must be one of " + Arrays.toString(AngleUnit.values()) + ", got \""
                        + unitName + "\"", e);
            }
            if (joints < 2) {
                throw root.corrupted("joints must be >= 2, got " + joints, null);
            }
            if (!(armLength > 0) || !Double.isFinite(armLength)) {
                throw root.corrupted("armLength must be finite and > 0, got " + armLength, null);
            }
            ContextLearner learner;
            try {
                learner = ContextLearner.fromState(LearnerFile.read(model, joints + 1));
            } catch (IllegalArgumentException e) {
                throw new InvalidLearnerFileException(Reason.CORRUPTED,
                        model + " is corrupted: " + e.getMessage(), e);
            }
            return new ArmModel(learner, joints, armLength, unit);
        } catch (NoClassDefFoundError e) {
            throw JacksonCheck.missing(e);
        }
    }
}
