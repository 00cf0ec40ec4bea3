package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.Measures;
import io.github.cnl.tasks.arm.AnswerRule;
import io.github.cnl.tasks.arm.GoalError;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.DoubleFunction;

/**
 * The authors' original implementation's exploitation ({@link AnswerRule#ORIGINAL}), of the planar
 * arm only: as the paper's, but the context is chosen with the angle perceptions holding the stale
 * values of the last training posture, and a predicted last angle outside [−π, π) is decoded to π.
 * A sweep cell's episode takes the postures and goals of the paper's episode of the same seed
 * ({@link ComparisonEpisode#of}), learnt in training order by the learner the paper's episode
 * builds ({@link LearnerInverseModel.Parameters} with the cell's values and
 * {@link LearnerInverseModel#learnerSeed}), so the learner and its counts are those of the paper's
 * row of the same cell and seed; only the answers differ. Each goal is answered once, by
 * {@link AnswerRule#ORIGINAL}. It saves no model.
 */
final class OriginalSweepEpisode implements ExploitationMethod {

    @Override
    public String name() {
        return "original";
    }

    @Override
    public String description() {
        return "the authors' implementation's: the context chosen with the stale angles of the last training"
                + " posture, a last angle outside [-pi, pi) decoded to pi; planar arm";
    }

    @Override
    public Measures run(Cell cell, long seed) {
        return run(cell, seed, AnswerRule.ORIGINAL);
    }

    /** Refuses a cell that is not of the planar arm. */
    @Override
    public void check(Cell cell) {
        if (cell.get(ArmAxes.TASK) != ArmTaskKind.PLANAR) {
            throw new IllegalArgumentException("--exploitation " + name() + " is for the planar arm only (--task"
                    + " planar)");
        }
    }

    @Override
    public Optional<AnswerRule> learnerRule() {
        return Optional.of(AnswerRule.ORIGINAL);
    }

    @Override
    public void checkSaving(Cell cell) {
        throw new IllegalArgumentException("--save-model saves the paper's learner (--exploitation paper) or the"
                + " reacher (--exploitation jacobian), not --exploitation " + name());
    }

    /**
     * @param cell a planar sweep cell
     * @param seed the episode's seed
     * @param rule how the learner answers the goals
     * @return its values under the sweep's metric names
     */
    Measures run(Cell cell, long seed, AnswerRule rule) {
        return answer(cell, seed, rule).measures();
    }

    /**
     * The picture of a cell's episode: its learner's contexts and the postures it answered.
     *
     * @param cell a planar sweep cell
     * @param seed the episode's seed
     * @param subtitle the picture's subtitle, its mean goal error aside
     * @return the picture, {@code subtitle} given the episode's mean goal error
     */
    @Override
    public ArmPictures.Picture picture(Cell cell, long seed, DoubleFunction<String> subtitle) {
        Answered a = answer(cell, seed, AnswerRule.ORIGINAL);
        List<Point2> ends = new ArrayList<>();
        for (int i = 0; i < a.data.training().size(); i++) {
            ends.add(a.data.arm().endEffector(a.data.training().posture(i)));
        }
        return new ArmPictures.Picture(a.data.arm(), a.model.snapshot(), ends, a.data.goals(), a.postures,
                subtitle.apply(a.measures().get("mean_error")));
    }

    private static Answered answer(Cell cell, long seed, AnswerRule rule) {
        ComparisonEpisode data = ComparisonEpisode.of(cell, seed);
        PlanarArm arm = data.arm();
        LearnerInverseModel model = new LearnerInverseModel("learner", arm, new LearnerInverseModel.Parameters(
                cell.get(ArmAxes.PRECISION), cell.get(ArmAxes.NEIGHBORHOOD), cell.get(ArmAxes.ERROR_MARGIN),
                cell.get(ArmAxes.ENDOGENOUS_WEIGHT), LearnerInverseModel.learnerSeed(seed)), rule,
                config -> ArmStudies.withOptions(config, cell));
        long t0 = System.nanoTime();
        model.train(data.training());
        long t1 = System.nanoTime();
        List<Point2> goals = data.goals();
        double[] errors = new double[goals.size()];
        List<double[]> postures = new ArrayList<>(goals.size());
        for (int i = 0; i < errors.length; i++) {
            Point2 goal = goals.get(i);
            double[] posture = model.solve(goal);
            postures.add(posture);
            errors[i] = GoalError.normalized(goal, arm.endEffector(posture), arm.reachableZone());
        }
        long t2 = System.nanoTime();
        return new Answered(data, model, postures, ArmStudies.measures(errors, Double.NaN, model.statistics(),
                (t1 - t0) * 1e-9, (t2 - t1) * 1e-9));
    }

    /** A cell's episode answered: its data, its trained model, the postures answered and the measures. */
    private record Answered(ComparisonEpisode data, LearnerInverseModel model, List<double[]> postures,
            Measures measures) {
    }
}
