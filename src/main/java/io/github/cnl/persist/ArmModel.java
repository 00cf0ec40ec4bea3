package io.github.cnl.persist;

import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.InverseKinematicsTask;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.core.ContextLearner;
import java.util.Objects;

/**
 * A learner of an arm's inverse kinematics together with the arm it was trained on, as
 * {@link ArmModelFile} saves and loads it: an arm of {@code joints} equal segments whose stretched
 * length is {@code armLength}, with angles handed to the learner in {@code angleUnit}.
 *
 * @param learner the learner (mutable; the record holds it, it does not copy it)
 * @param joints the number of joints, at least 2
 * @param armLength the stretched length of the arm, finite and &gt; 0
 * @param angleUnit the unit of the angles the learner sees
 */
public record ArmModel(ContextLearner learner, int joints, double armLength, AngleUnit angleUnit) {

    /**
     * Checks that the learner fits the arm's task.
     *
     * @param learner the learner (held, not copied)
     * @param joints the number of joints, at least 2
     * @param armLength the stretched length of the arm, finite and &gt; 0
     * @param angleUnit the unit of the angles the learner sees
     * @throws IllegalArgumentException if the arm is invalid or the learner does not have
     *     {@code joints + 1} perceptions
     */
    public ArmModel {
        Objects.requireNonNull(learner, "learner");
        Objects.requireNonNull(angleUnit, "angleUnit");
        InverseKinematicsTask task = new InverseKinematicsTask(PlanarArm.equalSegments(joints, armLength), angleUnit);
        if (learner.perceptions() != task.perceptions()) {
            throw new IllegalArgumentException("learner must have joints + 1 = " + task.perceptions()
                    + " perceptions for an arm of " + joints + " joints, got " + learner.perceptions());
        }
    }

    /** @return the arm: {@code joints} equal segments of total length {@code armLength} */
    public PlanarArm arm() {
        return PlanarArm.equalSegments(joints, armLength);
    }

    /** @return the inverse kinematics task of the arm in the model's angle unit */
    public InverseKinematicsTask task() {
        return new InverseKinematicsTask(arm(), angleUnit);
    }
}
