package io.github.cnl.tasks.arm;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.tasks.Answer;
import io.github.cnl.tasks.DescriptionReader;
import io.github.cnl.tasks.LearningTask;
import io.github.cnl.tasks.Query;
import io.github.cnl.tasks.TaskDescription;
import io.github.cnl.tasks.TaskLearner;
import io.github.cnl.tasks.VectorSource;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.random.RandomGenerator;

/**
 * The inverse kinematics of an arm as a {@link LearningTask} (paper §4): a planar arm of n equal
 * segments with its goals in the reachable disk ({@link #planar}), or a spatial arm with its goals
 * uniform in the reachable volume ({@link #spatial}).
 *
 * <p>A sample is a posture θ<sub>1</sub>..θ<sub>n</sub> in radians, drawn by the paper's
 * {@link Exploration} (θ<sub>1</sub> uniform on the circle, the others normal about 0 with
 * σ<sub>n</sub> = 2.5593 n<sup>−0.479</sup>). It gives the d + n − 1 perceptions (the end effector's
 * d coordinates, then θ<sub>1</sub>..θ<sub>n−1</sub>) and the one output θ<sub>n</sub>; angles enter
 * the learner wrapped to [−π, π) and expressed in the task's {@link AngleUnit}, positions in the
 * arm's length unit. A goal is a point of the task space, given to the learner as its first d
 * perceptions; the answer's completed angles and predicted θ<sub>n</sub> form the posture executed,
 * and the error is the distance from the goal to where that posture puts the end effector divided
 * by the reach diameter 2L (E<sub>T</sub> of paper §5.1). Immutable.
 *
 * <p>Description keys: {@code task} ({@code planar} or {@code spatial}), {@code joints},
 * {@code armLength} (default 50), {@code angleUnit} ({@code centiradian}, the default, or
 * {@code radian}), and for the planar arm {@code goals} ({@code area}, the default, or
 * {@code radius}) and {@code answerRule} ({@code original} for {@link AnswerRule#ORIGINAL}; absent
 * for the paper's rule, the default).
 */
public final class ArmTask implements KinematicTask {

    /** The {@code task} value of a planar arm. */
    public static final String PLANAR = "planar";
    /** The {@code task} value of a spatial arm. */
    public static final String SPATIAL = "spatial";
    /** The most joints of a planar arm task: its learner has joints + 1 perceptions. */
    public static final int MAX_PLANAR_JOINTS = LearnerConfig.MAX_PERCEPTIONS - 1;
    /**
     * The largest arm length, {@link ContextLearner#MAX_MAGNITUDE}: the end effector's coordinates are
     * perceptions, which the learner takes within that magnitude.
     */
    public static final double MAX_ARM_LENGTH = ContextLearner.MAX_MAGNITUDE;
    /** The smallest arm length, {@code 1 / MAX_ARM_LENGTH}. */
    public static final double MIN_ARM_LENGTH = 1 / MAX_ARM_LENGTH;

    private static final String[] AXES = {"x", "y", "z"};
    private static final String ANSWER_RULE = "answerRule";

    private final ArmKinematics arm;
    private final ReachableRegion reach;
    private final AngleUnit unit;
    private final TaskDescription description;
    private final AnswerRule rule;
    private final int[] goalIndices;

    private ArmTask(ArmKinematics arm, ReachableRegion reach, AngleUnit unit, TaskDescription description) {
        this(arm, reach, unit, description, AnswerRule.PAPER);
    }

    private ArmTask(ArmKinematics arm, ReachableRegion reach, AngleUnit unit, TaskDescription description,
            AnswerRule rule) {
        this.arm = arm;
        this.reach = reach;
        this.unit = unit;
        this.description = description;
        this.rule = rule;
        this.goalIndices = new int[arm.taskDimension()];
        for (int i = 0; i < goalIndices.length; i++) {
            goalIndices[i] = i;
        }
    }

    /**
     * The paper's task: a planar arm of equal segments.
     *
     * @param joints the number of joints n, in [2, {@value #MAX_PLANAR_JOINTS}] (the last angle is the output)
     * @param armLength the stretched length L, in [{@link #MIN_ARM_LENGTH}, {@link #MAX_ARM_LENGTH}]
     * @param unit the unit of the angles the learner sees
     * @param goals how goals are drawn in the reachable disk
     * @return the task
     * @throws IllegalArgumentException if an argument is out of range
     */
    public static ArmTask planar(int joints, double armLength, AngleUnit unit, GoalSampling goals) {
        Objects.requireNonNull(unit, "unit");
        Objects.requireNonNull(goals, "goals");
        if (joints < 2 || joints > MAX_PLANAR_JOINTS) {
            throw new IllegalArgumentException("joints must be in [2, " + MAX_PLANAR_JOINTS + "] for a planar arm"
                    + " task (the last angle is the output, the others are perceptions), got " + joints);
        }
        checkArmLength(armLength);
        PlanarArm arm = PlanarArm.equalSegments(joints, armLength);
        TaskDescription d = TaskDescription.of(TaskDescription.TASK, PLANAR, "joints", Integer.toString(joints),
                "armLength", TaskDescription.number(armLength), "angleUnit", DescriptionReader.name(unit),
                "goals", DescriptionReader.name(goals));
        return new ArmTask(arm, new PlanarReach(arm.reachableZone(), goals), unit, d);
    }

    /**
     * {@return the planar task of the paper's study: L = 50, centiradians, goals uniform over the area}
     *
     * @param joints the number of joints n, at least 2
     * @throws IllegalArgumentException if {@code joints < 2}
     */
    public static ArmTask planar(int joints) {
        return planar(joints, PlanarArm.DEFAULT_TOTAL_LENGTH, AngleUnit.CENTIRADIAN, GoalSampling.AREA);
    }

    /**
     * {@return this planar task answered by a rule: its learner's answers ({@link #answer}) and the
     *     postures they stand for ({@link #posture}) follow the rule; this task itself for the paper's
     *     rule}
     *
     * @param rule how a learner answers a goal
     * @throws IllegalArgumentException if the rule is the original implementation's and the task is
     *     not a planar arm's (that rule is the planar arm's only)
     */
    public ArmTask withAnswerRule(AnswerRule rule) {
        Objects.requireNonNull(rule, "rule");
        if (rule == this.rule) {
            return this;
        }
        if (!PLANAR.equals(description.task())) {
            throw new IllegalArgumentException("the original implementation's answer rule is the planar arm's only,"
                    + " got task=" + description.task());
        }
        Map<String, String> entries = new LinkedHashMap<>(description.entries());
        if (rule == AnswerRule.PAPER) {
            entries.remove(ANSWER_RULE);
        } else {
            entries.put(ANSWER_RULE, DescriptionReader.name(rule));
        }
        return new ArmTask(arm, reach, unit, new TaskDescription(entries), rule);
    }

    /** {@return how its learner answers a goal: the paper's rule unless {@link #withAnswerRule} said otherwise} */
    public AnswerRule answerRule() {
        return rule;
    }

    /**
     * A spatial arm ({@link SpatialArm}) with its goals uniform in its reachable volume.
     *
     * @param joints the number of joints n, in [3, 30] (see {@link SpatialReach})
     * @param armLength the stretched length L, in [{@link #MIN_ARM_LENGTH}, {@link #MAX_ARM_LENGTH}]
     * @param unit the unit of the angles the learner sees
     * @return the task
     * @throws IllegalArgumentException if an argument is out of range
     */
    public static ArmTask spatial(int joints, double armLength, AngleUnit unit) {
        Objects.requireNonNull(unit, "unit");
        SpatialReach.checkJoints(joints);
        checkArmLength(armLength);
        SpatialArm arm = new SpatialArm(joints, armLength);
        TaskDescription d = TaskDescription.of(TaskDescription.TASK, SPATIAL, "joints", Integer.toString(joints),
                "armLength", TaskDescription.number(armLength), "angleUnit", DescriptionReader.name(unit));
        return new ArmTask(arm, SpatialReach.of(arm), unit, d);
    }

    /**
     * {@return the spatial task with L = 50 and centiradians}
     *
     * @param joints the number of joints n, in [3, 30]
     * @throws IllegalArgumentException if {@code joints} is out of range
     */
    public static ArmTask spatial(int joints) {
        return spatial(joints, SpatialArm.DEFAULT_TOTAL_LENGTH, AngleUnit.CENTIRADIAN);
    }

    /**
     * Rebuilds a task from its {@link #description()}.
     *
     * @param description {@code task=planar} or {@code task=spatial} and the keys of the class comment
     * @return the task
     * @throws IllegalArgumentException if the task is neither, or a key is missing, unknown or out of range
     */
    public static ArmTask fromDescription(TaskDescription description) {
        Objects.requireNonNull(description, "description");
        DescriptionReader r = description.reader();
        String kind = description.task();
        ArmTask task;
        if (PLANAR.equals(kind)) {
            int joints = r.integer("joints", 2, MAX_PLANAR_JOINTS);
            double length = r.positive("armLength", PlanarArm.DEFAULT_TOTAL_LENGTH);
            AngleUnit unit = r.choice("angleUnit", AngleUnit.class, AngleUnit.CENTIRADIAN);
            GoalSampling goals = r.choice("goals", GoalSampling.class, GoalSampling.AREA);
            AnswerRule rule = r.choice(ANSWER_RULE, AnswerRule.class, AnswerRule.PAPER);
            r.finish();
            task = planar(joints, length, unit, goals).withAnswerRule(rule);
        } else if (SPATIAL.equals(kind)) {
            int joints = r.integer("joints", SpatialReach.MIN_JOINTS, SpatialReach.MAX_JOINTS);
            double length = r.positive("armLength", SpatialArm.DEFAULT_TOTAL_LENGTH);
            AngleUnit unit = r.choice("angleUnit", AngleUnit.class, AngleUnit.CENTIRADIAN);
            r.finish();
            task = spatial(joints, length, unit);
        } else {
            throw new IllegalArgumentException("an arm task is \"" + PLANAR + "\" or \"" + SPATIAL + "\", got task="
                    + kind);
        }
        return task;
    }

    private static void checkArmLength(double armLength) {
        if (!(armLength >= MIN_ARM_LENGTH && armLength <= MAX_ARM_LENGTH)) {
            throw new IllegalArgumentException("armLength must be in [" + MIN_ARM_LENGTH + ", " + MAX_ARM_LENGTH
                    + "], got " + armLength);
        }
    }

    /** {@return the arm: a {@link PlanarArm} or a {@link SpatialArm}} */
    @Override
    public ArmKinematics arm() {
        return arm;
    }

    /** {@return the region the end effector reaches, where goals are drawn} */
    public ReachableRegion reach() {
        return reach;
    }

    /** {@return the reach's diameter, 2L} */
    @Override
    public double errorScale() {
        return reach.diameter();
    }

    /** {@return false: the arms of equal segments are in length units} */
    @Override
    public boolean lengthsInMetres() {
        return false;
    }

    /** {@return the unit of the angles the learner sees} */
    @Override
    public AngleUnit unit() {
        return unit;
    }

    /** {@return the number of joints n} */
    public int joints() {
        return arm.joints();
    }

    /** {@return the indices of the goal's coordinates among the perceptions, 0..d−1 (a new array)} */
    public int[] goalIndices() {
        return goalIndices.clone();
    }

    @Override
    public int perceptions() {
        return arm.taskDimension() + arm.joints() - 1;
    }

    @Override
    public int outputs() {
        return 1;
    }

    /** @return x, y[, z], then theta1..theta(n−1) */
    @Override
    public List<String> perceptionNames() {
        List<String> names = new ArrayList<>();
        for (int i = 0; i < arm.taskDimension(); i++) {
            names.add(AXES[i]);
        }
        for (int k = 1; k < arm.joints(); k++) {
            names.add("theta" + k);
        }
        return List.copyOf(names);
    }

    /** @return theta<i>n</i> */
    @Override
    public List<String> outputNames() {
        return List.of("theta" + arm.joints());
    }

    /** @return n, a sample being a posture */
    @Override
    public int sampleLength() {
        return arm.joints();
    }

    /**
     * @param sample a posture θ<sub>1</sub>..θ<sub>n</sub> in radians
     * @return (x, y[, z], θ<sub>1</sub>, ..., θ<sub>n−1</sub>): the end effector, then the angles
     *     wrapped to [−π, π) and in {@link #unit()}
     */
    @Override
    public double[] perceptions(double[] sample) {
        checkPosture(sample);
        double[] end = arm.position(sample);
        int d = end.length;
        int n = arm.joints();
        double[] p = new double[d + n - 1];
        System.arraycopy(end, 0, p, 0, d);
        for (int k = 0; k < n - 1; k++) {
            p[d + k] = unit.toUnit(Angles.wrap(sample[k]));
        }
        return p;
    }

    /**
     * @param sample a posture θ<sub>1</sub>..θ<sub>n</sub> in radians
     * @return {θ<sub>n</sub>} wrapped to [−π, π) and in {@link #unit()}
     */
    @Override
    public double[] outputs(double[] sample) {
        checkPosture(sample);
        return new double[] {unit.toUnit(Angles.wrap(sample[sample.length - 1]))};
    }

    /** @return the paper's exploration: one uniform double, then one Gaussian per further joint */
    @Override
    public VectorSource exploration(RandomGenerator rng) {
        Exploration exploration = new Exploration(arm.joints(), rng);
        return exploration::nextPosture;
    }

    /** @return d, a goal being a point of the task space */
    @Override
    public int goalLength() {
        return arm.taskDimension();
    }

    /** @return goals drawn by {@link ReachableRegion#sample} */
    @Override
    public VectorSource goals(RandomGenerator rng) {
        Objects.requireNonNull(rng, "rng");
        return () -> reach.sample(rng);
    }

    @Override
    public boolean reachable(double[] goal) {
        return reach.contains(goal);
    }

    /** @return the goal's coordinates as the first d perceptions */
    @Override
    public Query query(double[] goal) {
        checkGoal(goal);
        return new Query(goalIndices, goal);
    }

    /**
     * {@return the learner's answer by the task's rule: its own ({@link TaskLearner#answer}) by the
     *     paper's, {@link TaskLearner#answerAsOriginal} by the original implementation's}
     */
    @Override
    public Answer answer(TaskLearner learner, Query query) {
        return rule.answer(learner, query);
    }

    @Override
    public double error(double[] goal, Answer answer) {
        checkGoal(goal);
        return distance(goal, arm.position(posture(answer))) / reach.diameter();
    }

    /**
     * The posture an answer stands for: θ<sub>1</sub>..θ<sub>n−1</sub> from its completed
     * perceptions d..d+n−2 and θ<sub>n</sub> from its output, converted to radians (not wrapped);
     * by the original implementation's rule, a θ<sub>n</sub> outside [−π, π) is decoded to π, as
     * the original decodes it.
     *
     * @param answer the learner's answer to a query of this task
     * @return a new array of the joint angles θ<sub>1</sub>..θ<sub>n</sub>, in radians
     * @throws IllegalArgumentException if the answer does not hold {@link #perceptions()} perceptions
     *     and one output, or an angle is not finite
     */
    public double[] posture(Answer answer) {
        Objects.requireNonNull(answer, "answer");
        double[] p = answer.perceptions();
        double[] o = answer.outputs();
        int d = arm.taskDimension();
        int n = arm.joints();
        if (p.length != perceptions()) {
            throw new IllegalArgumentException("answer must hold " + perceptions() + " perceptions (" + d
                    + " coordinates and n - 1 angles), got " + p.length);
        }
        if (o.length != 1) {
            throw new IllegalArgumentException("answer must hold 1 output (the last angle), got " + o.length);
        }
        double[] posture = new double[n];
        for (int k = 0; k < n - 1; k++) {
            double v = p[d + k];
            if (!Double.isFinite(v)) {
                throw new IllegalArgumentException("answer perception " + (d + k) + " must be finite, got " + v);
            }
            posture[k] = unit.toRadians(v);
        }
        if (!Double.isFinite(o[0])) {
            throw new IllegalArgumentException("answer output 0 must be finite, got " + o[0]);
        }
        posture[n - 1] = rule.lastAngle(unit.toRadians(o[0]));
        return posture;
    }

    @Override
    public TaskDescription description() {
        return description;
    }

    /**
     * The Euclidean distance, as {@link Math#hypot} folded over the coordinates (for two
     * coordinates exactly {@code Math.hypot(dx, dy)}).
     */
    static double distance(double[] a, double[] b) {
        double h = Math.abs(a[0] - b[0]);
        for (int i = 1; i < a.length; i++) {
            h = Math.hypot(h, a[i] - b[i]);
        }
        return h;
    }

    private void checkPosture(double[] posture) {
        Objects.requireNonNull(posture, "posture");
        if (posture.length != arm.joints()) {
            throw new IllegalArgumentException("posture must hold " + arm.joints() + " angles, got " + posture.length);
        }
        for (int k = 0; k < posture.length; k++) {
            if (!Double.isFinite(posture[k])) {
                throw new IllegalArgumentException("posture[" + k + "] must be finite, got " + posture[k]);
            }
        }
    }

    private void checkGoal(double[] goal) {
        Objects.requireNonNull(goal, "goal");
        int d = arm.taskDimension();
        if (goal.length != d) {
            throw new IllegalArgumentException("goal must hold " + d + " coordinates, got " + goal.length);
        }
        for (int i = 0; i < d; i++) {
            if (!Double.isFinite(goal[i])) {
                throw new IllegalArgumentException("goal[" + i + "] must be finite, got " + goal[i]);
            }
        }
    }

    /** Two arm tasks are equal when their descriptions are. */
    @Override
    public boolean equals(Object o) {
        return o instanceof ArmTask t && description.equals(t.description);
    }

    @Override
    public int hashCode() {
        return description.hashCode();
    }

    @Override
    public String toString() {
        return "ArmTask[" + description + "]";
    }
}
