#!/usr/bin/python3
"""An independent implementation of sgfpt's baseline laws (slotine_li, sliding_mode) on every
plant with the euler integrator (x <- x + h f(x), Q held over the period), from docs/model.md
§2, §14-16 and the evaluation orders given there; plain Python floats, no sgfpt code.

  reference.py DESCRIPTOR RUN_DIR [CYCLES]   compare RUN_DIR's series.csv and summary.json
  reference.py --guard cases.json            the values of tests/test_baseline_guard.cpp (hex)
"""
import json, math, sys, csv

def nominal(traj, t, n):
    q=[];dq=[];ddq=[]
    for j in range(n):
        c = traj['q%d'%(j+1)]
        a_q = c.get('offset',0.0); a_dq=0.0; a_ddq=0.0
        for h in c.get('terms',[]):
            A=h['amplitude']; w=h['omega']; ph=h.get('phase',0.0)
            arg = w*t+ph; sn=math.sin(arg); cs=math.cos(arg)
            a_q += A*sn; a_dq += A*w*cs; a_ddq -= A*(w*w)*sn
        q.append(a_q); dq.append(a_dq); ddq.append(a_ddq)
    return q,dq,ddq

ARM_DEF=dict(m1=1.0,l1=1.0,me=2.0,delta_e=0.5235987755982988,I1=0.12,lc1=0.5,Ie=0.25,lce=0.6)
DUF_DEF=dict(m=1.0,c=0.3,k=-1.0,k3=1.0)

class Arm:
    n=2
    def __init__(s,p):
        s.a1 = p['I1'] + p['m1']*(p['lc1']*p['lc1']) + p['Ie'] + p['me']*(p['lce']*p['lce']) + p['me']*(p['l1']*p['l1'])
        s.a2 = p['Ie'] + p['me']*(p['lce']*p['lce'])
        s.a3 = p['me']*p['l1']*p['lce']*math.cos(p['delta_e'])
        s.a4 = p['me']*p['l1']*p['lce']*math.sin(p['delta_e'])
    def theta(s): return [s.a1,s.a2,s.a3,s.a4]
    def Hh(s,q,dq):
        c2=math.cos(q[1]); s2=math.sin(q[1])
        H00 = s.a1 + 2.0*s.a3*c2 + 2.0*s.a4*s2
        H01 = s.a2 + s.a3*c2 + s.a4*s2
        H11 = s.a2
        eta = s.a3*s2 - s.a4*c2
        h0 = -eta*dq[1]*dq[0] - eta*(dq[0]+dq[1])*dq[1]
        h1 = eta*dq[0]*dq[0]
        return (H00,H01,H01,H11),(h0,h1)
    def acc(s,q,dq,Q):
        (H00,H01,H10,H11),(h0,h1)=s.Hh(q,dq)
        b0=Q[0]-h0; b1=Q[1]-h1
        det = H00*H11 - H01*H10
        return [(b0*H11 - H01*b1)/det, (H00*b1 - H10*b0)/det]
    def torque(s,q,dq,r):
        (H00,H01,H10,H11),(h0,h1)=s.Hh(q,dq)
        return [H00*r[0]+H01*r[1]+h0, H10*r[0]+H11*r[1]+h1]
    @staticmethod
    def Y(q,dq,dqr,ddqr):
        c2=math.cos(q[1]); s2=math.sin(q[1])
        u = 2.0*ddqr[0]+ddqr[1]
        w = dq[1]*dqr[0] + dq[0]*dqr[1] + dq[1]*dqr[1]
        return [[ddqr[0], ddqr[1], u*c2 - w*s2, u*s2 + w*c2],
                [0.0, ddqr[0]+ddqr[1], c2*ddqr[0] + s2*dq[0]*dqr[0], s2*ddqr[0] - c2*dq[0]*dqr[0]]]

class Duf:
    n=1
    def __init__(s,p): s.m=p['m']; s.c=p['c']; s.k=p['k']; s.k3=p['k3']
    def theta(s): return [s.m,s.c,s.k,s.k3]
    def h(s,q,dq): return s.c*dq[0] + s.k*q[0] + s.k3*q[0]*q[0]*q[0]
    def acc(s,q,dq,Q): return [(Q[0]-s.h(q,dq))/s.m]
    def torque(s,q,dq,r): return [s.m*r[0] + s.h(q,dq)]
    @staticmethod
    def Y(q,dq,dqr,ddqr): return [[ddqr[0], dqr[0], q[0], q[0]*q[0]*q[0]]]

class Vdp:
    n=1
    def __init__(s,p): s.m=p['m']; s.mu=p['mu']; s.k=p['k']
    def theta(s): return [s.m,s.mu,s.k]
    def h(s,q,dq): return -s.mu*(1.0-q[0]*q[0])*dq[0] + s.k*q[0]
    def acc(s,q,dq,Q): return [(Q[0]-s.h(q,dq))/s.m]
    def torque(s,q,dq,r): return [s.m*r[0] + s.h(q,dq)]
    @staticmethod
    def Y(q,dq,dqr,ddqr): return [[ddqr[0], -(1.0-q[0]*q[0])*dqr[0], q[0]]]

class Pend:
    n=2
    def __init__(s,p): s.m=p['m']; s.L=p['L']; s.g=p['g']
    def theta(s): return [s.m*(s.L*s.L), s.m*s.g*s.L]
    def hh(s,q,dq):
        mL2=s.m*(s.L*s.L); sn=math.sin(q[0]); c=math.cos(q[0])
        return mL2,sn,(-mL2*sn*c*(dq[1]*dq[1]) + s.m*s.g*s.L*sn, 2.0*mL2*sn*c*dq[0]*dq[1])
    def acc(s,q,dq,Q):
        mL2,sn,h=s.hh(q,dq); return [(Q[0]-h[0])/mL2, (Q[1]-h[1])/(mL2*(sn*sn))]
    def torque(s,q,dq,r):
        mL2,sn,h=s.hh(q,dq); return [mL2*r[0]+h[0], mL2*(sn*sn)*r[1]+h[1]]
    @staticmethod
    def Y(q,dq,dqr,ddqr):
        s1=math.sin(q[0]); c1=math.cos(q[0])
        return [[ddqr[0] - s1*c1*dq[1]*dqr[1], s1],[s1*s1*ddqr[1] + s1*c1*(dq[1]*dqr[0] + dq[0]*dqr[1]), 0.0]]

def run(d):
    pl = d.get('plant',{}); kind = pl.get('kind')
    if kind=='two_link_arm': P=Arm; defs=ARM_DEF
    elif kind=='duffing': P=Duf; defs=DUF_DEF
    elif kind=='van_der_pol': P=Vdp; defs=dict(m=1.0,mu=1.0,k=1.0)
    elif kind in (None,'pendulum'): P=Pend; defs=dict(m=0.5,L=1.5,g=9.81)
    else: raise SystemExit('plant')
    pp = dict(defs); pp.update({k:v for k,v in pl.items() if k!='kind'})
    plant = P(pp)
    c = d['controller']; m = c.get('model',{'kind':'exact'})
    if m.get('kind','exact')=='exact': mp = pp
    elif P is Pend: mp = dict(m=m.get('m',1.0),L=m.get('L',1.0),g=m.get('g',10.0))
    else:
        mp = dict(pp); mp.update({k:v for k,v in m.items() if k!='kind'})
    model = P(mp)
    n=P.n; T=c.get('period',1e-3); law=c['law']; lam=c.get('lambda',20.0)
    h=d['integrator'].get('step',1e-4); sub=round(T/h)
    dur=d['duration']; N=int(round(dur/T))  # check control_cycle_count
    traj=d['trajectory']
    if 'initial_state' in d:
        q=list(d['initial_state']['q']); dq=list(d['initial_state']['qdot'])
    else:
        q,dq,_=nominal(traj,0.0,n)
    if law=='slotine_li':
        KD=c.get('KD',[100.0]*n); G=c['gamma']; th=list(c.get('theta0',model.theta()))
    else:
        K=c.get('K',[10.0]*n); phi=c.get('phi',0.05)
    frm = d.get('metrics',{}).get('from',0.0)
    rows=[]
    met=dict(iae=[0.0]*n,ise=[0.0]*n,effort=[0.0]*n,max_abs_torque=[0.0]*n,torque_variation=[0.0]*n,max_abs_error=[0.0]*n,sumsq=[0.0]*n)
    cnt=0; Qprev=None
    for k in range(N):
        t=float(k)*T
        qn,dqn,ddqn = nominal(traj,t,n)
        e=[qn[j]-q[j] for j in range(n)]; de=[dqn[j]-dq[j] for j in range(n)]
        dqr=[dqn[j]+lam*e[j] for j in range(n)]; ddqr=[ddqn[j]+lam*de[j] for j in range(n)]
        s=[dq[j]-dqr[j] for j in range(n)]
        if law=='slotine_li':
            Y=P.Y(q,dq,dqr,ddqr); p=len(th)
            Q=[]
            for i in range(n):
                yt=0.0
                for j in range(p): yt+=Y[i][j]*th[j]
                Q.append(yt-KD[i]*s[i])
            thk=list(th)
            for j in range(p):
                yts=0.0
                for i in range(n): yts+=Y[i][j]*s[i]
                th[j]=th[j]-(T*G[j])*yts
        else:
            cmd=[ddqr[j]-K[j]*min(1.0,max(-1.0,s[j]/phi)) for j in range(n)]
            Q=model.torque(q,dq,cmd)
        x=q+dq
        for _ in range(sub):
            a=plant.acc(x[:n],x[n:],Q)
            f=x[n:]+a
            x=[x[i]+h*f[i] for i in range(2*n)]
        f=plant.acc(x[:n],x[n:],Q)
        if t>=frm:
            for j in range(n):
                ae=abs(e[j]); se=e[j]*e[j]
                met['max_abs_error'][j]=max(met['max_abs_error'][j],ae)
                met['sumsq'][j]+=se
                met['iae'][j]+=T*ae; met['ise'][j]+=T*se; met['effort'][j]+=T*(Q[j]*Q[j])
                met['max_abs_torque'][j]=max(met['max_abs_torque'][j],abs(Q[j]))
                if cnt>0: met['torque_variation'][j]+=abs(Q[j]-Qprev[j])
            Qprev=Q; cnt+=1
        row=[t]+q+dq+qn+ddqr+s+f+Q+(thk if law=='slotine_li' else [])
        rows.append(row)
        q=x[:n]; dq=x[n:]
    met['rms_error']=[math.sqrt(v/cnt) for v in met['sumsq']]
    return rows,met,q+dq

def compare(desc, outdir, ncmp=None):
    d=json.load(open(desc))
    rows,met,fs=run(d)
    with open(outdir+'/series.csv') as f:
        r=list(csv.reader(f))
    hdr=r[0]; data=[[float(v) for v in l] for l in r[1:]]
    ncmp = ncmp or len(rows)
    print(desc, 'rows sim', len(data), 'ref', len(rows), 'hdr', ','.join(hdr))
    maxrel=0.0; nbitdiff=0; first=None
    for k in range(min(ncmp,len(rows),len(data))):
        for i,(a,b) in enumerate(zip(data[k],rows[k])):
            if a!=b:
                nbitdiff+=1
                rel=abs(a-b)/max(abs(a),abs(b),1e-300)
                if first is None: first=(k,hdr[i],a,b)
                maxrel=max(maxrel,rel)
    print('  series: values differing', nbitdiff, 'max rel', maxrel, 'first', first)
    s=json.load(open(outdir+'/summary.json'))
    ms=s.get('metrics',s)
    for key in ['iae','ise','effort','max_abs_torque','torque_variation','max_abs_error','rms_error']:
        got=ms.get(key); ref=met[key]
        same = got==ref
        print('  %-17s %s %s' % (key, 'bit-equal' if same else 'DIFF', '' if same else (got, ref)))
    print('  final_state', 'bit-equal' if s.get('final_state')==fs else ('DIFF', s.get('final_state'), fs))

def guard(path):
    for d in json.load(open(path)):
        rows, met, fs = run(d)
        print(d['name'])
        print('  final_state', ', '.join(x.hex() for x in fs))
        for key in ['iae', 'effort', 'torque_variation']:
            print('  %-16s' % key, ', '.join(x.hex() for x in met[key]))

if __name__=='__main__':
    if sys.argv[1] == '--guard':
        guard(sys.argv[2])
    else:
        compare(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv)>3 else None)
