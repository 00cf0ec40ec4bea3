package io.github.cnl.reach;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The closed loop a robot would run to reach a goal, A attempts (A = 1 is the open loop):
 * <ol>
 *   <li>the first posture is the {@link JacobianExploitation}'s answer;</li>
 *   <li>the arm executes it and its landing is observed ({@link World}); the observed situation is
 *       stored in the exploitation's {@link SampleStore} and learnt by every
 *       {@link ObservationLearner} given, as one more exogenous situation each;</li>
 *   <li>the next attempt starts from the best observed posture so far (the start included: its
 *       position is data), with the start's Jacobian corrected by the least-change multi-secant
 *       update through every observation of this goal relative to that posture
 *       (exact through each in the limit of short steps, each weighed against its chord's
 *       curvature: {@link SecantCorrection}), the same damped step, and the same shrink except that only the part
 *       of the step outside the span of the observed displacements is uncertain: along those the
 *       corrected Jacobian is fixed by the observations;</li>
 *   <li>the loop stops after A executions, or once a landing is within the tolerance.</li>
 * </ol>
 * A Jacobian of support 0 (a model that holds everywhere: {@link ExactJacobian}'s, or a chain's
 * structure fitted once, {@link ChainJacobian}) is asked again at the posture each
 * attempt starts from instead, and a step from a posture whose previous step landed no nearer to
 * the goal is at most a quarter as long as that one; a learnt provider is asked only at the start
 * (docs/SPECIFICATION.md §14 says why). A goal outside the reachable zone is replaced by the nearest reachable point, and the result
 * says so. Not thread-safe.
 */
public final class ClosedLoop {

    private final JacobianExploitation exploitation;
    private final World world;
    private final ReachableSet reachable;
    private final List<ObservationLearner> learners;
    private final ReachSettings settings;
    private final int n;
    private final int d;
    private final DampedStep damped;

    /** The factor the damping of a learnt Jacobian's step is divided by after a step that improved, multiplied by after one that did not. */
    static final double DAMPING_FACTOR = 3;
    /** The smallest fraction of λ the damping of a learnt Jacobian's step is brought down to. */
    static final double DAMPING_FLOOR = 1e-3;

    /**
     * @param exploitation the open loop, whose store, provider and settings (attempts included) the
     *     loop uses
     * @param world where executed postures land
     * @param reachable the reachable set of the task space (what a goal outside it is replaced by)
     * @param learners the learners of every execution besides the store (the forward model, the
     *     paper's inverse learner...); the store itself must not be among them
     * @throws IllegalArgumentException if the store is among the learners, or the zone's dimension
     *     is not the task's
     */
    ClosedLoop(JacobianExploitation exploitation, World world, ReachableSet reachable,
            List<? extends ObservationLearner> learners) {
        this.exploitation = Objects.requireNonNull(exploitation, "exploitation");
        this.world = Objects.requireNonNull(world, "world");
        this.reachable = Objects.requireNonNull(reachable, "reachable");
        this.learners = List.copyOf(Objects.requireNonNull(learners, "learners"));
        for (ObservationLearner l : this.learners) {
            if (l == exploitation.samples()) {
                throw new IllegalArgumentException("learners must not hold the exploitation's sample store:"
                        + " the loop stores every execution there itself");
            }
        }
        this.settings = exploitation.settings();
        this.n = exploitation.samples().joints();
        this.d = exploitation.samples().taskDimension();
        if (reachable.dimension() != d) {
            throw new IllegalArgumentException("reachable has " + reachable.dimension()
                    + " dimensions, the task " + d);
        }
        this.damped = new DampedStep(n, d);
    }

    /** {@return the settings: attempts, tolerance, damping, starts and error scale} */
    public ReachSettings settings() {
        return settings;
    }

    /**
     * Reaches for a goal with up to A executions, each learnt.
     *
     * @param requested d finite coordinates (not modified)
     * @return the errors after each attempt, the executions and the best posture
     * @throws IllegalArgumentException if the goal is malformed (then nothing is executed), or the
     *     world's observation is (the executions before it stay stored and learnt)
     * @throws IllegalStateException if the store is empty or the provider has no data
     */
    public ReachResult reach(double[] requested) {
        Vectors.check(requested, d, "goal");
        double[] goal = reachable.nearest(requested);
        boolean projected = !reachable.contains(requested);
        double diameter = reachable.diameter();
        ReachPlan plan = exploitation.plan(goal);
        List<double[]> postures = new ArrayList<>();
        List<double[]> positions = new ArrayList<>();
        List<Double> caps = new ArrayList<>();
        postures.add(plan.anchorPosture());
        positions.add(plan.anchorPosition());
        caps.add(Double.POSITIVE_INFINITY);
        double startError = Vectors.distance(goal, plan.anchorPosition()) / diameter;
        int attempts = settings.attempts();
        double[] errors = new double[attempts];
        double[] landings = new double[attempts];
        double best = Double.POSITIVE_INFINITY;
        int bestIndex = -1;
        int executions = 0;
        boolean exact = plan.jacobian().support() == 0;
        double nu = 1;
        for (int k = 0; k < attempts; k++) {
            int base = k == 0 ? 0 : nearest(goal, positions);
            double[] posture = k == 0 ? plan.posture()
                    : nextPosture(plan, goal, postures, positions, base, caps.get(base), nu * settings.damping());
            double[] landed = observe(posture);
            executions++;
            postures.add(posture);
            positions.add(landed);
            caps.add(Double.POSITIVE_INFINITY);
            double distance = Vectors.distance(goal, landed);
            if (k > 0 && !exact) {
                nu = distance < Vectors.distance(goal, positions.get(base)) ? Math.max(DAMPING_FLOOR, nu / DAMPING_FACTOR)
                        : Math.min(1, nu * DAMPING_FACTOR);
            }
            if (exact && distance >= Vectors.distance(goal, positions.get(base))) {
                double[] step = new double[n];
                JointSpace.difference(posture, postures.get(base), step);
                caps.set(base, Vectors.norm(step) / 4);
            }
            double e = distance / diameter;
            landings[k] = e;
            if (e < best) {
                best = e;
                bestIndex = postures.size() - 1;
            }
            errors[k] = best;
            if (e <= settings.tolerance()) {
                for (int r = k + 1; r < attempts; r++) {
                    errors[r] = best;
                }
                break;
            }
        }
        return new ReachResult(requested, goal, projected, startError, errors,
                java.util.Arrays.copyOf(landings, executions), executions, postures.get(bestIndex),
                positions.get(bestIndex));
    }

    private static int nearest(double[] goal, List<double[]> positions) {
        int base = 0;
        double nearest = Double.POSITIVE_INFINITY;
        for (int i = 0; i < positions.size(); i++) {
            double e = Vectors.distance(goal, positions.get(i));
            if (e < nearest) {
                nearest = e;
                base = i;
            }
        }
        return base;
    }

    private double[] observe(double[] posture) {
        double[] landed = world.execute(posture.clone());
        Vectors.check(landed, d, "the world's observed position");
        exploitation.samples().learn(posture, landed);
        for (ObservationLearner l : learners) {
            l.learn(posture, landed);
        }
        return landed.clone();
    }

    private double[] nextPosture(ReachPlan plan, double[] goal, List<double[]> postures, List<double[]> positions, int base,
            double cap, double damping) {
        boolean exact = plan.jacobian().support() == 0;
        LocalJacobian prior = exact ? exploitation.jacobians().at(postures.get(base)) : plan.jacobian();
        double[][] jacobian = exact ? prior.view() : SecantCorrection.corrected(prior.view(), postures, positions, base,
                prior.support());
        double[] basePosition = positions.get(base);
        double[] error = new double[d];
        for (int c = 0; c < d; c++) {
            error[c] = goal[c] - basePosition[c];
        }
        double[] step = new double[n];
        exploitation.dampedStep(damped, jacobian, error, exact ? settings.damping() : damping, postures.get(base), step);
        double[] uncertain = SecantCorrection.unobserved(step, postures, base);
        DampedStep.shrink(jacobian, error, prior.support() / settings.errorScale(), step, uncertain);
        double length = Vectors.norm(step);
        if (length > cap) {
            for (int j = 0; j < n; j++) {
                step[j] *= cap / length;
            }
        }
        double[] next = postures.get(base).clone();
        for (int j = 0; j < n; j++) {
            next[j] += step[j];
        }
        return exploitation.within(next);
    }
}
