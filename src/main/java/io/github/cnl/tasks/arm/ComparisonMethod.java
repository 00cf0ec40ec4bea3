package io.github.cnl.tasks.arm;

import java.util.Objects;
import java.util.function.IntToDoubleFunction;

/**
 * One method of an {@link InverseModelComparison}: a name for the report and a way to make a fresh,
 * untrained {@link InverseModel} for an arm and an experience.
 *
 * @param name the method's name in {@code compare.csv}: not blank, without comma, quote or line break
 * @param factory makes a fresh model for an arm and an experience seed
 */
public record ComparisonMethod(String name, Factory factory) {

    /** Makes a fresh model for an arm and an experience seed. */
    @FunctionalInterface
    public interface Factory {
        /**
         * @param arm the arm of the experience
         * @param experienceSeed the experience's seed; a method with randomness of its own derives
         *     its stream from it
         * @return a fresh, untrained model
         */
        InverseModel create(PlanarArm arm, long experienceSeed);
    }

    /**
     * Checks the name.
     *
     * @param name the method's name in {@code compare.csv}: not blank, without comma, quote or line break
     * @param factory makes a fresh model for an arm and an experience seed
     * @throws IllegalArgumentException if the name is blank or holds a comma, quote or line break
     */
    public ComparisonMethod {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(factory, "factory");
        if (name.isBlank() || name.chars().anyMatch(c -> c == ',' || c == '"' || c == '\n' || c == '\r')) {
            throw new IllegalArgumentException(
                    "method name must be non-blank, without comma, quote or line break, got \"" + name + "\"");
        }
    }

    /**
     * @param arm the arm of the experience
     * @param experienceSeed the experience's seed
     * @return a fresh, untrained model of this method
     */
    public InverseModel create(PlanarArm arm, long experienceSeed) {
        return Objects.requireNonNull(factory.create(arm, experienceSeed), "model made by " + name);
    }

    /** @return the nearest-neighbour method, named {@value NearestNeighborInverseModel#NAME} */
    public static ComparisonMethod nearestNeighbor() {
        return new ComparisonMethod(NearestNeighborInverseModel.NAME, (arm, seed) -> new NearestNeighborInverseModel());
    }

    /**
     * @return damped least squares with the default limits, named
     *     {@value DampedLeastSquaresInverseModel#NAME}
     */
    public static ComparisonMethod dampedLeastSquares() {
        return new ComparisonMethod(DampedLeastSquaresInverseModel.NAME,
                (arm, seed) -> new DampedLeastSquaresInverseModel(arm));
    }

    /**
     * The context learner, with the learner seed of {@link LearningExperience}
     * ({@link LearnerInverseModel#learnerSeed}) and a neighbourhood multiplier chosen per arm.
     *
     * @param name the method's name
     * @param parameters the learner's parameters; their neighbourhood multiplier and seed are replaced
     * @param neighborhoodByJoints the neighbourhood multiplier k_N for a number of joints
     * @return the method
     */
    public static ComparisonMethod learner(String name, LearnerInverseModel.Parameters parameters,
            IntToDoubleFunction neighborhoodByJoints) {
        Objects.requireNonNull(parameters, "parameters");
        Objects.requireNonNull(neighborhoodByJoints, "neighborhoodByJoints");
        return new ComparisonMethod(name, (arm, seed) -> new LearnerInverseModel(name, arm, parameters
                .withNeighborhoodMultiplier(neighborhoodByJoints.applyAsDouble(arm.joints()))
                .withSeed(LearnerInverseModel.learnerSeed(seed))));
    }
}
