#!/usr/bin/env python3
"""Separable CMA-ES (Ros & Hansen 2008: diagonal covariance) over the runner's constants.

Same trial as tune.py (a candidate run.yaml in a private project root, `athletics sim` on a
straight run of SECONDS at each SPEED, a fall ends the trial) and the same score (time without
a fall minus a speed-tracking penalty, summed over speeds). Each constant is searched in units
of its tune.py step (additive) or in log space (multiplicative), so one unit is a sensible
change for every constant. Candidates are evaluated --jobs at a time. Every candidate is
appended to LOG (JSON lines); the best run.yaml so far is written to BEST.
usage: cmaes.py --params a,b,c --speeds 3,4,5 --seconds 6 --generations 20 --popsize 10
                --log L.jsonl --best B.yaml [--sigma 0.6] [--jobs 2] [--start run.yaml] [--seed 1]"""
import argparse, json, math, os, random, shutil, tempfile, time
from concurrent.futures import ThreadPoolExecutor
import tune

def decode(text, params, base, x):
    for p, b, xi in zip(params, base, x):
        kind, step = tune.space(p)
        value = b * math.exp(step * xi) if kind == 'mul' else b + step * xi
        text = tune.set_value(text, p, value)
    return text

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--params', required=True); ap.add_argument('--speeds', default='4')
    ap.add_argument('--seconds', type=float, default=6); ap.add_argument('--generations', type=int, default=20)
    ap.add_argument('--popsize', type=int, default=10); ap.add_argument('--sigma', type=float, default=0.6)
    ap.add_argument('--jobs', type=int, default=2); ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--start', default=os.path.join(tune.ROOT, 'assets/behaviours/run.yaml'))
    ap.add_argument('--exe', default=os.path.join(tune.ROOT, 'build-run/bin/athletics'))
    ap.add_argument('--log', required=True); ap.add_argument('--best', required=True)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    params = a.params.split(',')
    speeds = [float(s) for s in a.speeds.split(',')]
    text = tune.read_yaml(a.start)
    base = [tune.get_value(text, p) for p in params]
    n, lam = len(params), a.popsize
    mu = lam // 2
    weights = [math.log(mu + 0.5) - math.log(i + 1) for i in range(mu)]
    wsum = sum(weights); weights = [w / wsum for w in weights]
    mueff = 1 / sum(w * w for w in weights)
    cs = (mueff + 2) / (n + mueff + 5); ds = 1 + 2 * max(0, math.sqrt((mueff - 1) / (n + 1)) - 1) + cs
    cc = (4 + mueff / n) / (n + 4 + 2 * mueff / n)
    c1 = 2 / ((n + 1.3) ** 2 + mueff) * (n + 2) / 3          # separable: learning rates × (n+2)/3
    cmu = min(1 - c1, 2 * (mueff - 2 + 1 / mueff) / ((n + 2) ** 2 + mueff) * (n + 2) / 3)
    chi = math.sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n))
    mean, sigma, diag = [0.0] * n, a.sigma, [1.0] * n
    ps, pc = [0.0] * n, [0.0] * n
    log = open(a.log, 'a')
    tmps = [tempfile.mkdtemp(prefix='cmaes_run_') for _ in range(lam)]
    best_score = -1e9

    def evaluate(k, x):
        cand = decode(text, params, base, x)
        s, d = tune.score(a.exe, tmps[k], cand, speeds, a.seconds)
        return s, d, cand

    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for g in range(a.generations):
            zs = [[rng.gauss(0, 1) for _ in range(n)] for _ in range(lam)]
            xs = [[mean[i] + sigma * math.sqrt(diag[i]) * z[i] for i in range(n)] for z in zs]
            results = list(pool.map(lambda kx: evaluate(*kx), enumerate(xs)))
            for x, (s, d, cand) in zip(xs, results):
                values = {p: round(tune.get_value(cand, p), 5) for p in params}
                log.write(json.dumps({'generation': g, 'score': s, 'detail': d, 'values': values, 'time': time.time()}) + '\n')
                if s > best_score:
                    best_score = s
                    open(a.best, 'w').write(cand)
            log.flush()
            order = sorted(range(lam), key=lambda k: -results[k][0])
            old = mean[:]
            mean = [sum(weights[j] * xs[order[j]][i] for j in range(mu)) for i in range(n)]
            step = [(mean[i] - old[i]) / sigma for i in range(n)]
            ps = [(1 - cs) * ps[i] + math.sqrt(cs * (2 - cs) * mueff) * step[i] / math.sqrt(diag[i]) for i in range(n)]
            psn = math.sqrt(sum(v * v for v in ps))
            hs = psn / math.sqrt(1 - (1 - cs) ** (2 * (g + 1))) < (1.4 + 2 / (n + 1)) * chi
            pc = [(1 - cc) * pc[i] + (math.sqrt(cc * (2 - cc) * mueff) * step[i] if hs else 0) for i in range(n)]
            for i in range(n):
                rank_mu = sum(weights[j] * ((xs[order[j]][i] - old[i]) / sigma) ** 2 for j in range(mu))
                diag[i] = (1 - c1 - cmu) * diag[i] + c1 * pc[i] ** 2 + cmu * rank_mu
            sigma *= math.exp((cs / ds) * (psn / chi - 1))
            top = results[order[0]]
            print(f'generation {g}: best {top[0]:.3f} {top[1]}  mean score {sum(r[0] for r in results) / lam:.3f}  sigma {sigma:.3f}', flush=True)
    for t in tmps: shutil.rmtree(t, ignore_errors=True)
    print('best', best_score, flush=True)

if __name__ == '__main__':
    main()
