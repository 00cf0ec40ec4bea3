package io.github.cnl.tasks.chain;

import io.github.cnl.tasks.Answer;
import io.github.cnl.tasks.DescriptionReader;
import io.github.cnl.tasks.LearningTask;
import io.github.cnl.tasks.Query;
import io.github.cnl.tasks.TaskDescription;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.ArmKinematics;
import io.github.cnl.tasks.arm.JointLimits;
import io.github.cnl.tasks.arm.KinematicTask;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.random.RandomGenerator;

/**
 * The inverse kinematics of a robot read from its URDF description, position only, as a
 * {@link LearningTask}: the {@link KinematicChain} from its root link to a tip link.
 *
 * <p>A sample is a posture q<sub>1</sub>..q<sub>n</sub> in the URDF's units (radians, metres for a
 * prismatic joint), drawn uniformly within the joint limits ({@link JointLimits#sample}; a
 * continuous joint in [−π, π)). As for the arms of {@code io.github.cnl.tasks.arm.ArmTask}, it gives
 * the 3 + n − 1 perceptions (the tip's x, y, z in metres, then q<sub>1</sub>..q<sub>n−1</sub>, as
 * they are: neither wrapped nor converted) and the one output q<sub>n</sub>. A goal is the forward
 * kinematics of a fresh posture drawn the same way, so every goal can be reached; the error of an
 * answer is the distance from the goal to where its posture puts the tip, divided by 2L, L the
 * chain's {@link KinematicChain#totalLength()} (an upper bound of the reach), and
 * {@link #distance} gives it in metres. {@link #reachable} can only say whether a goal lies within
 * that bound. Immutable.
 *
 * <p>Description keys: {@code task=urdf}, then either {@code robot} (a bundled robot,
 * {@link UrdfRobot#BUNDLED}) or {@code urdf} (the URDF document's whole text), and {@code tip} (the
 * tip link; absent, the robot's single leaf).
 */
public final class ChainTask implements KinematicTask {

    /** The {@code task} value of a chain read from a URDF description. */
    public static final String URDF = "urdf";

    private static final int[] GOAL_INDICES = {0, 1, 2};

    private final KinematicChain chain;
    private final TaskDescription description;

    private ChainTask(KinematicChain chain, TaskDescription description) {
        if (chain.joints() < 2) {
            throw new UrdfException("a chain task needs >= 2 movable joints (the last one is the output, the others"
                    + " are perceptions), chain " + chain.jointNames() + " has " + chain.joints());
        }
        this.chain = chain;
        this.description = description;
    }

    /**
     * {@return the task of that robot's chain}
     *
     * @param robot one of {@link UrdfRobot#BUNDLED}
     * @param tip the tip link, or null for the robot's single leaf
     * @throws IllegalArgumentException if the robot is unknown, or as {@link UrdfRobot#chain(String)}
     */
    public static ChainTask bundled(String robot, String tip) {
        KinematicChain chain = chainOf(UrdfRobot.bundled(robot), tip);
        return new ChainTask(chain, TaskDescription.of(TaskDescription.TASK, URDF, "robot", robot, "tip", chain.tip()));
    }

    /**
     * {@return the task of that robot's chain}
     *
     * @param urdf the text of a URDF document (kept whole in the description)
     * @param tip the tip link, or null for the robot's single leaf
     * @throws UrdfException as {@link UrdfRobot#parse(String)} and {@link UrdfRobot#chain(String)}
     */
    public static ChainTask fromUrdf(String urdf, String tip) {
        Objects.requireNonNull(urdf, "urdf");
        KinematicChain chain = chainOf(UrdfRobot.parse(urdf), tip);
        return new ChainTask(chain, TaskDescription.of(TaskDescription.TASK, URDF, "urdf", urdf, "tip", chain.tip()));
    }

    /**
     * Rebuilds a task from its {@link #description()}.
     *
     * @param description {@code task=urdf} and the keys of the class comment
     * @return the task
     * @throws IllegalArgumentException if a key is missing, unknown or both {@code robot} and
     *     {@code urdf} are given, or as {@link #bundled} and {@link #fromUrdf}
     */
    public static ChainTask fromDescription(TaskDescription description) {
        Objects.requireNonNull(description, "description");
        if (!URDF.equals(description.task())) {
            throw new IllegalArgumentException("a chain task is \"" + URDF + "\", got task=" + description.task());
        }
        DescriptionReader r = description.reader();
        String robot = r.string("robot", null);
        String urdf = r.string("urdf", null);
        String tip = r.string("tip", null);
        r.finish();
        if ((robot == null) == (urdf == null)) {
            throw new IllegalArgumentException("task description (task=urdf): give exactly one of \"robot\" (one of "
                    + String.join(", ", UrdfRobot.BUNDLED) + ") and \"urdf\" (the document's text), got "
                    + (robot == null ? "neither" : "both"));
        }
        return robot != null ? bundled(robot, tip) : fromUrdf(urdf, tip);
    }

    private static KinematicChain chainOf(UrdfRobot robot, String tip) {
        return tip == null ? robot.chain() : robot.chain(tip);
    }

    /** {@return the chain} */
    public KinematicChain chain() {
        return chain;
    }

    /** {@return the chain, the arm of this task} */
    @Override
    public ArmKinematics arm() {
        return chain;
    }

    /** {@return true: a robot's description is in metres} */
    @Override
    public boolean lengthsInMetres() {
        return true;
    }

    /** {@return radians: the learner sees and answers the joint values as the description gives them} */
    @Override
    public AngleUnit unit() {
        return AngleUnit.RADIAN;
    }

    /** {@return the joint limits the samples and goals are drawn within} */
    public JointLimits limits() {
        return chain.jointLimits();
    }

    /** {@return the indices of the goal's x, y, z among the perceptions, {0, 1, 2} (a new array)} */
    public int[] goalIndices() {
        return GOAL_INDICES.clone();
    }

    /** @return 3 + n − 1 */
    @Override
    public int perceptions() {
        return 2 + chain.joints();
    }

    @Override
    public int outputs() {
        return 1;
    }

    /** @return x, y, z, then the names of the first n − 1 joints */
    @Override
    public List<String> perceptionNames() {
        List<String> names = new ArrayList<>(List.of("x", "y", "z"));
        names.addAll(chain.jointNames().subList(0, chain.joints() - 1));
        return List.copyOf(names);
    }

    /** @return the name of the last joint */
    @Override
    public List<String> outputNames() {
        return List.of(chain.jointNames().get(chain.joints() - 1));
    }

    /** @return n, a sample being a posture */
    @Override
    public int sampleLength() {
        return chain.joints();
    }

    @Override
    public double[] perceptions(double[] sample) {
        double[] end = chain.position(sample);
        int n = chain.joints();
        double[] p = new double[2 + n];
        System.arraycopy(end, 0, p, 0, 3);
        System.arraycopy(sample, 0, p, 3, n - 1);
        return p;
    }

    @Override
    public double[] outputs(double[] sample) {
        chain.position(sample);
        return new double[] {sample[sample.length - 1]};
    }

    /** @return postures uniform within the limits, one double per joint */
    @Override
    public VectorSource exploration(RandomGenerator rng) {
        Objects.requireNonNull(rng, "rng");
        JointLimits limits = chain.jointLimits();
        return () -> limits.sample(rng);
    }

    /** @return 3 */
    @Override
    public int goalLength() {
        return 3;
    }

    /** @return the tip's positions at postures uniform within the limits */
    @Override
    public VectorSource goals(RandomGenerator rng) {
        Objects.requireNonNull(rng, "rng");
        JointLimits limits = chain.jointLimits();
        return () -> chain.position(limits.sample(rng));
    }

    /** @return whether the goal has 3 finite coordinates within {@link KinematicChain#totalLength()} of the base */
    @Override
    public boolean reachable(double[] goal) {
        if (goal == null || goal.length != 3) {
            return false;
        }
        for (double v : goal) {
            if (!Double.isFinite(v)) {
                return false;
            }
        }
        return Math.sqrt(goal[0] * goal[0] + goal[1] * goal[1] + goal[2] * goal[2]) <= chain.totalLength();
    }

    @Override
    public Query query(double[] goal) {
        checkGoal(goal);
        return new Query(GOAL_INDICES, goal);
    }

    @Override
    public double error(double[] goal, Answer answer) {
        return distance(goal, answer) / (2 * chain.totalLength());
    }

    /**
     * {@return the distance from the goal to where the answer's posture puts the tip, metres}
     *
     * @param goal the goal asked for
     * @param answer the learner's answer to {@link #query(double[]) query(goal)}
     * @throws IllegalArgumentException if the goal or the answer is malformed
     */
    public double distance(double[] goal, Answer answer) {
        checkGoal(goal);
        double[] p = chain.position(posture(answer));
        double dx = p[0] - goal[0];
        double dy = p[1] - goal[1];
        double dz = p[2] - goal[2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * The posture an answer stands for: q<sub>1</sub>..q<sub>n−1</sub> from its completed
     * perceptions 3..n+1 and q<sub>n</sub> from its output, each brought within its joint's limits
     * (a learnt answer may fall just outside: the robot cannot take it).
     *
     * @param answer the learner's answer to a query of this task
     * @return a new posture
     * @throws IllegalArgumentException if the answer does not hold {@link #perceptions()} perceptions
     *     and one output, or a value is not finite
     */
    public double[] posture(Answer answer) {
        Objects.requireNonNull(answer, "answer");
        double[] p = answer.perceptions();
        double[] o = answer.outputs();
        int n = chain.joints();
        if (p.length != perceptions() || o.length != 1) {
            throw new IllegalArgumentException("answer must hold " + perceptions() + " perceptions and 1 output, got "
                    + p.length + " and " + o.length);
        }
        double[] q = new double[n];
        System.arraycopy(p, 3, q, 0, n - 1);
        q[n - 1] = o[0];
        for (int k = 0; k < n; k++) {
            if (!Double.isFinite(q[k])) {
                throw new IllegalArgumentException("answer joint " + chain.jointNames().get(k) + " must be finite, got "
                        + q[k]);
            }
        }
        return chain.jointLimits().clamp(q);
    }

    private static void checkGoal(double[] goal) {
        Objects.requireNonNull(goal, "goal");
        if (goal.length != 3) {
            throw new IllegalArgumentException("goal must hold 3 coordinates (x, y, z), got " + goal.length);
        }
        for (int i = 0; i < 3; i++) {
            if (!Double.isFinite(goal[i])) {
                throw new IllegalArgumentException("goal[" + i + "] must be finite, got " + goal[i]);
            }
        }
    }

    @Override
    public TaskDescription description() {
        return description;
    }

    /** Two chain tasks are equal when their descriptions are. */
    @Override
    public boolean equals(Object o) {
        return o instanceof ChainTask t && description.equals(t.description);
    }

    @Override
    public int hashCode() {
        return description.hashCode();
    }

    @Override
    public String toString() {
        return "ChainTask[" + chain + "]";
    }
}
