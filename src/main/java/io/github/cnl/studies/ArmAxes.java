package io.github.cnl.studies;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerOptions;
import io.github.cnl.core.model.UpdateWeighting;
import io.github.cnl.experiment.Axis;
import io.github.cnl.reach.Reacher;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.chain.UrdfRobot;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;

/**
 * The axes of the arm studies, defaults the paper's. Only the arm's own axes ({@link #JOINTS},
 * {@link #ARM_LENGTH}) enter the seed: cells that differ in a learner parameter, a protocol count,
 * the goal sampling or the method share their episodes' postures and goals, so that comparing
 * them is a paired comparison. The {@link #TASK} enters the seed too, but only when it is not its
 * default (planar), so the planar study keeps its seeds.
 */
public final class ArmAxes {

    /** The arm learnt: planar (default) or spatial; enters the seed when spatial. */
    public static final Axis<ArmTaskKind> TASK = Axis.enums("task", ArmTaskKind.class, ArmTaskKind.PLANAR, true)
            .describedAs("Task: planar (the paper's arm in the plane), spatial (the 3-D arm, joints >= 3) or urdf"
                    + " (a robot's chain, --urdf)");
    /**
     * The robot of {@code --task urdf}: a bundled robot's name or a URDF file's path, empty for none;
     * not in the seed (two robots of one plan see the same draws).
     */
    public static final Axis<String> URDF = Axis.whole("urdf", String.class, "", false, String::strip, s -> s)
            .describedAs("With --task urdf: a bundled robot (" + String.join(", ", UrdfRobot.BUNDLED)
                    + ") or a URDF file");
    /** The tip link of {@code --task urdf}'s chain, empty for the robot's single leaf; not in the seed. */
    public static final Axis<String> TIP = Axis.whole("tip", String.class, "", false, String::strip, s -> s)
            .describedAs("With --task urdf: the chain's tip link (empty: the robot's single leaf link)");
    /** Number of joints of an arm of equal segments, in [2, {@value ArmTask#MAX_PLANAR_JOINTS}]; enters the seed. */
    public static final Axis<Integer> JOINTS = Axis.ints("joints", 3, true,
            v -> v >= 2 && v <= ArmTask.MAX_PLANAR_JOINTS, "in [2, " + ArmTask.MAX_PLANAR_JOINTS + "]")
            .describedAs("Number of joints, in [2, " + ArmTask.MAX_PLANAR_JOINTS + "]");
    /** Total arm length, in [{@link ArmTask#MIN_ARM_LENGTH}, {@link ArmTask#MAX_ARM_LENGTH}]; enters the seed. */
    public static final Axis<Double> ARM_LENGTH = Axis.doubles("arm_length", 50, true,
            v -> v >= ArmTask.MIN_ARM_LENGTH && v <= ArmTask.MAX_ARM_LENGTH,
            "in [" + ArmTask.MIN_ARM_LENGTH + ", " + ArmTask.MAX_ARM_LENGTH + "]")
            .describedAs("Total arm length L, in length units, in [" + ArmTask.MIN_ARM_LENGTH + ", "
                    + ArmTask.MAX_ARM_LENGTH + "]");
    /** Precision range ρ, in (0, 1]: {@link LearnerOptions#PRECISION_RANGE}. */
    public static final Axis<Double> PRECISION = LearnerOptionAxis.doubles(LearnerOptions.PRECISION_RANGE);
    /** Neighbourhood multiplier k_N &ge; 0, 0 = no cooperation: {@link LearnerOptions#NEIGHBORHOOD_MULTIPLIER}. */
    public static final Axis<Double> NEIGHBORHOOD = LearnerOptionAxis.doubles(LearnerOptions.NEIGHBORHOOD_MULTIPLIER);
    /**
     * Error margin ε &gt; 0 on the joint angles the learner predicts, in centiradians (the unit the arm's
     * angles are learnt in; {@code predict} prints angles in radians): {@link LearnerOptions#ERROR_MARGIN},
     * described in the arm's unit.
     */
    public static final Axis<Double> ERROR_MARGIN = LearnerOptionAxis.doubles(LearnerOptions.ERROR_MARGIN)
            .describedAs("Error margin ε > 0 on the predicted joint angles, in centiradians"
                    + " (1 = 0.01 rad; 'cnl predict' prints angles in radians)");
    /**
     * Weight of endogenous situations, in [{@value LearnerConfig#MIN_WEIGHT}, 1): what the learner accepts,
     * {@link LearnerOptions#ENDOGENOUS_WEIGHT}.
     */
    public static final Axis<Double> ENDOGENOUS_WEIGHT = LearnerOptionAxis.doubles(LearnerOptions.ENDOGENOUS_WEIGHT);
    /** Learning cycles: training postures, at least 1. */
    public static final Axis<Integer> TRAIN = Axis.ints("train", 1000, false, v -> v >= 1, ">= 1")
            .describedAs("Learning cycles (training postures)");
    /** Exploitation cycles: goals, at least 1. */
    public static final Axis<Integer> EXPLOIT = Axis.ints("exploit", 200, false, v -> v >= 1, ">= 1")
            .describedAs("Exploitation cycles (goals)");
    /** How goals are drawn: uniform over the reachable area, or uniform radius. */
    public static final Axis<GoalSampling> GOALS = Axis.enums("goals", GoalSampling.class, GoalSampling.AREA, false)
            .describedAs("Goal sampling: area (uniform over the reachable area) or radius (uniform radius)");
    /**
     * The method of a comparison ({@link AnswerMethod}), written by its name; methods sort by name: the
     * axis of the built-in methods ({@link AnswerMethods#builtIn()}).
     */
    public static final Axis<AnswerMethod> METHOD = AnswerMethods.builtIn().axis();
    /**
     * How a sweep's goals are answered ({@link ExploitationMethod}), written by its name: the paper's
     * exploitation (default), through learnt Jacobians, or the original implementation's; not in the
     * seed: the exploitation axis of the built-in registry ({@link AnswerMethods#exploitationAxis()}).
     */
    public static final Axis<ExploitationMethod> EXPLOITATION = AnswerMethods.builtIn().exploitationAxis();
    /**
     * Executions per goal, the one attempts convention of every study: 0 for an answer that is not
     * executed (every method but the closed loop), k &ge; 1 for a closed loop of k executions, each
     * learnt ({@code --exploitation jacobian}, compare's {@code closed-loop}); not in the seed.
     */
    public static final Axis<Integer> ATTEMPTS = Axis.ints("attempts", 0, false, v -> v >= 0, ">= 0")
            .describedAs("Executions per goal: 0 = the answer is not executed (open loop, every method but the"
                    + " closed loop), k >= 1 = a closed loop of k executions (--exploitation jacobian; compare's"
                    + " closed-loop, one row per k, the other methods at 0 whatever the list)");
    /** The comparison's best k_N by number of joints. */
    public static final Axis<BestNeighborhoods> BEST_NEIGHBORHOOD = Axis.whole("best_neighborhood",
            BestNeighborhoods.class, BestNeighborhoods.NONE, false, BestNeighborhoods::parse,
            BestNeighborhoods::toString)
            .describedAs("Best neighbourhood multiplier per number of joints for learner-kN-best, e.g. 2=4,3=6;"
                    + " arms not listed get 8");

    /**
     * How a model update gives its situations their weight: {@code artificial} (the paper's) or {@code rows};
     * {@link LearnerOptions#UPDATE_WEIGHTING}.
     */
    public static final Axis<UpdateWeighting> UPDATE_WEIGHTING = LearnerOptionAxis.enums(
            LearnerOptions.UPDATE_WEIGHTING, w -> w == UpdateWeighting.ROW_WEIGHTS ? "rows" : "artificial");
    /**
     * The neighbourhood's cap in count, 0 for none (the paper's radius only); not in the seed;
     * {@link LearnerOptions#NEIGHBORHOOD_CAP}.
     */
    public static final Axis<Integer> NEIGHBORHOOD_CAP = LearnerOptionAxis.ints(LearnerOptions.NEIGHBORHOOD_CAP);

    /**
     * Where the Jacobian methods' Jacobians come from ({@link Reacher.JacobianSource}): the contexts
     * of a forward model learnt by context agents (the default, the paper's agents), a local fit over
     * the stored situations, or the structure of a serial chain fitted to them (3-D tasks; the default
     * of a robot's chain, {@code --task urdf}, see {@link ArmStudies#withRobotValues}); not in the
     * seed, so the sources of one plan see the same postures and goals.
     */
    public static final Axis<Reacher.JacobianSource> JACOBIANS = Axis.of("jacobians", Reacher.JacobianSource.class,
            Reacher.JacobianSource.CONTEXTS, false, ArmAxes::jacobianSource, s -> s.name().toLowerCase(Locale.ROOT),
            Comparator.naturalOrder())
            .describedAs("Where the Jacobian methods' Jacobians come from: contexts (a forward model learnt by context"
                    + " agents; the default), samples (a local fit over the stored situations) or chain (the structure"
                    + " of a serial chain of revolute joints fitted to them; --task spatial or urdf, the default of"
                    + " --task urdf)");

    private static Reacher.JacobianSource jacobianSource(String text) {
        for (Reacher.JacobianSource s : Reacher.JacobianSource.values()) {
            if (s.name().toLowerCase(Locale.ROOT).equals(text)) {
                return s;
            }
        }
        throw new IllegalArgumentException("--jacobians must be contexts, samples or chain, got '" + text + "'");
    }

    /**
     * The learner options beyond the paper's parameters (those of {@link EpisodeParameters}), in their
     * columns' order: the settings of every study, set on each of its learners, written in each row. A cell
     * at all their defaults runs the paper's learner.
     */
    static final List<LearnerOptionAxis<?>> LEARNER_OPTIONS = List.of(
            new LearnerOptionAxis<>(LearnerOptions.UPDATE_WEIGHTING, UPDATE_WEIGHTING),
            new LearnerOptionAxis<>(LearnerOptions.NEIGHBORHOOD_CAP, NEIGHBORHOOD_CAP));

    /** {@return the axes of {@link #LEARNER_OPTIONS}, in their order} */
    static List<Axis<?>> learnerOptionAxes() {
        return LEARNER_OPTIONS.stream().<Axis<?>>map(LearnerOptionAxis::axis).toList();
    }

    private ArmAxes() {
    }
}
