package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.Measures;
import io.github.cnl.reach.ClosedLoop;
import io.github.cnl.reach.JacobianExploitation;
import io.github.cnl.reach.ReachResult;
import io.github.cnl.reach.ReachableSet;
import io.github.cnl.reach.Reacher;
import io.github.cnl.reach.ReacherFile;
import io.github.cnl.reach.ReacherModel;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.arm.ArmKinematics;
import io.github.cnl.tasks.arm.KinematicDampedLeastSquares;
import io.github.cnl.tasks.arm.KinematicTask;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.DoubleFunction;

/**
 * The exploitation through learnt Jacobians: damped least squares on local Jacobians of a forward
 * model learnt by context agents, on the planar or the spatial arm or a robot's chain. A sweep
 * cell's episode takes the postures and goals every method of a comparison sees with the same seed
 * ({@link AnswerData#of}: for the planar arm those of {@link ComparisonEpisode#of}, for another task
 * the streams of {@link Episode}: exploration from {@code derive(seed, 1)}, goals from
 * {@code derive(seed, 2)}),
 * learnt by a {@link Reacher} whose forward model is seeded from stream {@value #FORWARD_STREAM} of
 * the episode seed and whose inverse learner is the paper's with the cell's parameters (seeded as
 * the paper's learner of that episode); with {@link ArmAxes#ATTEMPTS} 0 each goal is answered by
 * the open loop and nothing is executed, with k &ge; 1 it is reached by the closed loop in k
 * executions, each learnt. The error is the answer's (the best landing's after the last attempt), over
 * the reach diameter; the learner's counts are the inverse learner's. Its learnt model is the
 * reacher with its task ({@link ReacherFile}).
 */
final class JacobianSweepEpisode implements ExploitationMethod {

    /** The stream of the episode seed the forward model's learner is seeded from. */
    static final long FORWARD_STREAM = 4;

    /** The context learners an episode keeps, at most, for the memory estimate. */
    private static final int LEARNERS = 4;

    @Override
    public String name() {
        return "jacobian";
    }

    @Override
    public String description() {
        return "damped least squares on local Jacobians of a forward model learnt by context agents";
    }

    @Override
    public Measures run(Cell cell, long seed) {
        return answer(cell, seed).measures;
    }

    @Override
    public boolean executes() {
        return true;
    }

    @Override
    public int learners() {
        return LEARNERS;
    }

    /** Saves every cell's reacher. */
    @Override
    public void checkSaving(Cell cell) {
    }

    /**
     * Runs the episode and gives its reacher, with the task it learnt, once every goal is answered
     * (for k &ge; 1 attempts it has learnt every execution too).
     */
    @Override
    public Measures runSaving(Cell cell, long seed, Consumer<LearntModel> learnt) {
        Answered a = answer(cell, seed);
        ReacherModel model = new ReacherModel(a.reacher, a.task);
        learnt.accept(file -> ReacherFile.write(file, model));
        return a.measures;
    }

    /**
     * The picture of a planar cell's episode: its inverse learner's contexts and the postures
     * answered (the best executed posture of the closed loop).
     *
     * @param cell a planar sweep cell
     * @param seed the episode's seed
     * @param subtitle the picture's subtitle, given the episode's mean goal error
     * @return the picture
     */
    @Override
    public ArmPictures.Picture picture(Cell cell, long seed, DoubleFunction<String> subtitle) {
        Answered a = answer(cell, seed);
        PlanarArm arm = (PlanarArm) a.data.arm();
        List<Point2> ends = new ArrayList<>();
        for (double[] p : a.data.postures()) {
            ends.add(arm.endEffector(p));
        }
        List<Point2> goals = new ArrayList<>();
        for (double[] g : a.data.goals()) {
            goals.add(new Point2(g[0], g[1]));
        }
        return new ArmPictures.Picture(arm, a.reacher.inverseLearner().orElseThrow().snapshot(), ends, goals,
                a.postures, subtitle.apply(a.measures.get("mean_error")));
    }

    private static Answered answer(Cell cell, long seed) {
        AnswerData data = AnswerData.of(cell, seed);
        KinematicTask task = data.task() != null ? data.task() : ArmStudies.parameters(cell, seed).task();
        ArmKinematics arm = data.arm();
        Reacher reacher = reacher(cell, arm, ReachingInverseModel.lengthScale(cell, task), seed);
        long t0 = System.nanoTime();
        for (double[] p : data.postures()) {
            reacher.learn(p, arm.position(p));
        }
        long t1 = System.nanoTime();
        ReachableSet reachable = ReachableSet.of(arm);
        double[][] goals = data.goals();
        double[] errors = new double[goals.length];
        List<double[]> postures = new ArrayList<>(errors.length);
        if (cell.get(ArmAxes.ATTEMPTS) == 0) {
            JacobianExploitation open = reacher.openLoop();
            for (int i = 0; i < errors.length; i++) {
                double[] goal = goals[i];
                double[] posture = open.solve(goal);
                postures.add(posture);
                errors[i] = KinematicDampedLeastSquares.distance(goal, arm.position(posture)) / reachable.diameter();
            }
        } else {
            ClosedLoop loop = reacher.closedLoop(arm::position, reachable);
            for (int i = 0; i < errors.length; i++) {
                ReachResult result = loop.reach(goals[i]);
                postures.add(result.posture());
                errors[i] = result.finalError();
            }
        }
        long t2 = System.nanoTime();
        return new Answered(data, task, reacher, postures, ArmStudies.measures(errors, data.metresPerShare(),
                reacher.inverseLearner().orElseThrow().statistics(), (t1 - t0) * 1e-9, (t2 - t1) * 1e-9));
    }

    /** A cell's episode answered: its data, its task, its reacher, the postures answered and the measures. */
    private record Answered(AnswerData data, KinematicTask task, Reacher reacher, List<double[]> postures,
            Measures measures) {
    }

    /**
     * @param cell a sweep cell
     * @param arm its arm
     * @param seed the episode's seed
     * @return the cell's reacher: the forward model seeded from stream {@value #FORWARD_STREAM} with
     *     the cell's k_N ({@link ArmAxes#NEIGHBORHOOD}: it is the answering learner's), the
     *     paper's inverse learner with the cell's parameters, both with the cell's learner options
     *     ({@link ArmAxes#UPDATE_WEIGHTING}, {@link ArmAxes#NEIGHBORHOOD_CAP}), and
     *     {@link ArmAxes#ATTEMPTS} attempts (at least 1: the open loop reads none), within the arm's
     *     joint limits where it has some
     */
    static Reacher reacher(Cell cell, ArmKinematics arm, double lengthScale, long seed) {
        LearnerInverseModel.Parameters inverse = new LearnerInverseModel.Parameters(cell.get(ArmAxes.PRECISION),
                cell.get(ArmAxes.NEIGHBORHOOD), cell.get(ArmAxes.ERROR_MARGIN), cell.get(ArmAxes.ENDOGENOUS_WEIGHT),
                LearnerInverseModel.learnerSeed(seed));
        Reacher.Builder b = ReachingInverseModel.builder(arm, lengthScale, seed, cell)
                .forwardModel(ReachingInverseModel.forwardModel(lengthScale, seed)
                        .withNeighborhoodMultiplier(cell.get(ArmAxes.NEIGHBORHOOD)))
                .inverseLearner(inverse)
                .reach(ReachingInverseModel.reachSettings(lengthScale).attempts(Math.max(1, cell.get(ArmAxes.ATTEMPTS)))
                        .build());
        arm.limits().ifPresent(b::limits);
        return b.build();
    }
}
