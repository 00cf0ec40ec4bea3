package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;
import io.github.cnl.tasks.arm.AnswerRule;
import io.github.cnl.tasks.arm.DampedLeastSquaresInverseModel;
import io.github.cnl.tasks.arm.InverseModel;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.NearestNeighborInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import java.util.ArrayList;
import java.util.List;

/**
 * The inverse models a comparison runs side by side, the values of {@link ArmAxes#METHOD}: each
 * makes a fresh, untrained model for a cell, an arm and an experience seed. The methods of one
 * experience share its seed (the method does not enter it), so they see the same postures and goals.
 * A new method is one more constant here.
 */
public enum ComparisonMethod {
    /** The posture of the nearest training end point: data only. */
    NEAREST_NEIGHBOUR(NearestNeighborInverseModel.NAME) {
        @Override
        public InverseModel create(Cell cell, PlanarArm arm, long experienceSeed) {
            return new NearestNeighborInverseModel();
        }
    },
    /** Damped least squares on the exact kinematics: data and the arm's model; the error floor. */
    DAMPED_LEAST_SQUARES(DampedLeastSquaresInverseModel.NAME) {
        @Override
        public InverseModel create(Cell cell, PlanarArm arm, long experienceSeed) {
            return new DampedLeastSquaresInverseModel(arm);
        }
    },
    /** The context learner without cooperation (k_N = 0). */
    LEARNER_WITHOUT_COOPERATION("learner-kN0") {
        @Override
        public InverseModel create(Cell cell, PlanarArm arm, long experienceSeed) {
            return learner(csvName(), cell, arm, experienceSeed, 0);
        }

        @Override
        public String neighborhood(Cell cell) {
            return Double.toString(0.0);
        }
    },
    /** The context learner with the best k_N of the arm ({@link ArmAxes#BEST_NEIGHBORHOOD}). */
    LEARNER_BEST_NEIGHBORHOOD("learner-kN-best") {
        @Override
        public InverseModel create(Cell cell, PlanarArm arm, long experienceSeed) {
            return learner(csvName(), cell, arm, experienceSeed,
                    cell.get(ArmAxes.BEST_NEIGHBORHOOD).of(arm.joints()));
        }

        @Override
        public String neighborhood(Cell cell) {
            return Double.toString(cell.get(ArmAxes.BEST_NEIGHBORHOOD).of(cell.get(ArmAxes.JOINTS)));
        }
    },
    /** The open-loop Jacobian exploitation of a forward model learnt by context agents; executes nothing. */
    JACOBIAN("jacobian") {
        @Override
        public InverseModel create(Cell cell, PlanarArm arm, long experienceSeed) {
            return new ReachingInverseModel(csvName(), arm, 0, experienceSeed, cell);
        }

        @Override
        public String neighborhood(Cell cell) {
            return ReachingInverseModel.forwardNeighborhood();
        }
    },
    /** The closed loop on the same forward model, {@link ArmAxes#ATTEMPTS} executions per goal. */
    CLOSED_LOOP("closed-loop") {
        @Override
        public InverseModel create(Cell cell, PlanarArm arm, long experienceSeed) {
            return new ReachingInverseModel(csvName(), arm, cell.get(ArmAxes.ATTEMPTS), experienceSeed,
                    cell);
        }

        @Override
        public String neighborhood(Cell cell) {
            return ReachingInverseModel.forwardNeighborhood();
        }

        @Override
        public boolean executes() {
            return true;
        }
    };

    /** The other names a method is read by: {@code learner} is the paper's exploitation with the best k_N. */
    private static final java.util.Map<String, String> ALIASES = java.util.Map.of("learner", "learner-kN-best");

    private final String csvName;

    ComparisonMethod(String csvName) {
        this.csvName = csvName;
    }

    /** {@return the method's name in {@code compare.csv}} */
    public String csvName() {
        return csvName;
    }

    /**
     * Makes a fresh model.
     *
     * @param cell the comparison's cell: the learners read ρ, ε, w_endo and the best k_N from it
     * @param arm the arm of the experience
     * @param experienceSeed the experience's seed; a method with randomness of its own derives its
     *     stream from it (the learners take {@link LearnerInverseModel#learnerSeed})
     * @return an untrained model
     */
    public abstract InverseModel create(Cell cell, PlanarArm arm, long experienceSeed);

    /**
     * {@return the neighbourhood multiplier k_N of the learner that answers, as written in
     *     {@code compare.csv}; empty for a method without a learner}
     *
     * @param cell a comparison's cell of this method
     */
    public String neighborhood(Cell cell) {
        return "";
    }

    /** {@return whether the method executes postures on the arm (then it has rows per attempt count)} */
    public boolean executes() {
        return false;
    }

    /** A learner answering by the cell's {@link ArmAxes#EXPLOITATION}: the original's rule, else the paper's. */
    private static InverseModel learner(String name, Cell cell, PlanarArm arm, long seed, double kN) {
        AnswerRule rule = cell.get(ArmAxes.EXPLOITATION) == ArmExploitation.ORIGINAL ? AnswerRule.ORIGINAL
                : AnswerRule.PAPER;
        return new LearnerInverseModel(name, arm, new LearnerInverseModel.Parameters(cell.get(ArmAxes.PRECISION), kN,
                cell.get(ArmAxes.ERROR_MARGIN), cell.get(ArmAxes.ENDOGENOUS_WEIGHT),
                LearnerInverseModel.learnerSeed(seed)), rule, config -> ArmStudies.withOptions(config, cell));
    }

    /**
     * {@return the method}
     *
     * @param name a method's name in {@code compare.csv}, or an alias ({@code learner})
     * @throws IllegalArgumentException if no method has that name
     */
    public static ComparisonMethod named(String name) {
        String canonical = ALIASES.getOrDefault(name, name);
        for (ComparisonMethod m : values()) {
            if (m.csvName.equals(canonical)) {
                return m;
            }
        }
        throw new IllegalArgumentException("method must be one of " + names() + ", got '" + name + "'");
    }

    /** {@return the methods' names, comma-separated, in declaration order} */
    public static String names() {
        List<String> names = new ArrayList<>();
        for (ComparisonMethod m : values()) {
            names.add(m.csvName);
        }
        return String.join(", ", names) + " (learner: learner-kN-best)";
    }
}
